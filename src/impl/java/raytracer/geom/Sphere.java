package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.kernel.SphereKernel;
import raytracer.kernel.SurfaceKernel;
import raytracer.math.Constants;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/**
 * A sphere; a ray sees only its nearer intersection, so a ray starting inside sees nothing. Hits lie
 * at distances of at least {@code Constants.EPS}, and their {@code getPoint()} is the course's, lifted
 * along the outward normal ({@link FloatError#coursePoint}).
 */
class Sphere extends BBoxedPrimitive implements FlatPrimitive {

    private final Point c;
    private final float r;

    Sphere(final Point c, final float r) {
        // The box that bounds what the kernel hits, as the engine's searches have it (not c ± r
        // rounded to nearest, which may cut a cap off the sphere far from the origin).
        super(ShapeBoxes.sphere(c, r));
        this.c = c;
        this.r = r;
    }

    @Override
    public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        final Point o = ray.base();
        final Vec3 d = ray.dir();
        final float t = SphereKernel.intersect(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), c.x(), c.y(), c.z(), r,
                FloatError.hitTmin(tmin), tmax);
        return Float.isNaN(t) ? Hit.No.get() : new SphereHit(ray, obj, t);
    }

    @Override
    public void flatten(final GeometrySink sink) {
        sink.sphere(c.x(), c.y(), c.z(), r);
    }

    @Override
    public Hit hitAt(final Ray ray, final Obj obj, final int part, final float t, final float u, final float v) {
        return new SphereHit(ray, obj, t);
    }

    private final class SphereHit implements Hit {
        private final Ray ray;
        private final Obj obj;
        private final float t;
        /** Point, error bound and normal, computed together on first use. */
        private float[] surface;

        SphereHit(final Ray ray, final Obj obj, final float t) {
            this.ray = ray;
            this.obj = obj;
            this.t = t;
        }

        @Override
        public boolean hits() {
            return true;
        }

        @Override
        public float getParameter() {
            return t;
        }

        /** The ray's point projected onto the sphere in double (see {@link SurfaceKernel#sphere}). */
        private float[] surface() {
            if (surface == null) {
                final Point o = ray.base();
                final Vec3 d = ray.dir();
                final float[] f = new float[SurfaceKernel.SIZE];
                SurfaceKernel.sphere(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), t, c.x(), c.y(), c.z(), r, f);
                surface = f;
            }
            return surface;
        }

        /** As the course's skeleton has it: the ray's point lifted along the outward normal. */
        @Override
        public Point getPoint() {
            return FloatError.coursePoint(ray, t, getNormal());
        }

        @Override
        public Point getSurfacePoint() {
            return TriangleHit.point(surface(), SurfaceKernel.POINT);
        }

        @Override
        public Vec3 getPointError() {
            return TriangleHit.vector(surface(), SurfaceKernel.ERROR);
        }

        @Override
        public Vec3 getNormal() {
            return TriangleHit.vector(surface(), SurfaceKernel.NORMAL);
        }

        @Override
        public Vec2 getUV() {
            return Util.computeSphereUV(getNormal());
        }

        @Override
        public Obj get() {
            return obj;
        }
    }

    @Override
    public int hashCode() {
        return 31 * c.hashCode() + Float.floatToIntBits(r);
    }

    @Override
    public boolean equals(final Object obj) {
        if (!(obj instanceof Sphere))
            return false;
        final Sphere o = (Sphere) obj;
        return c.equals(o.c) && Constants.isEqual(r, o.r);
    }

    @Override
    public String toString() {
        return "Sphere[c=" + c + ", r=" + r + "]";
    }
}
