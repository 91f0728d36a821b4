package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.kernel.PlaneKernel;
import raytracer.kernel.SurfaceKernel;
import raytracer.math.Constants;
import raytracer.math.FloatError;
import raytracer.math.ONB;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/**
 * An infinite plane in Hesse normal form: unit normal n and distance d = n·supp from the origin.
 * Hits report n itself, whichever side the ray comes from, at distances of at least
 * {@code Constants.EPS}, and their {@code getPoint()} is the course's, lifted along n
 * ({@link FloatError#coursePoint}).
 */
class Plane extends BBoxedPrimitive implements FlatPrimitive {

    private final Vec3 n;
    private final Point supp;
    private final float d;
    /** The texture axes, {@code ONB.fromW(n)}. */
    private final ONB basis;

    /** @param n the unit normal */
    Plane(final Vec3 n, final Point supp) {
        this.n = n;
        this.supp = supp;
        this.d = n.dot(supp);
        this.basis = ONB.fromW(n);
    }

    @Override
    public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        final Point o = ray.base();
        final Vec3 dir = ray.dir();
        final float t = PlaneKernel.intersect(o.x(), o.y(), o.z(), dir.x(), dir.y(), dir.z(), supp.x(),
                supp.y(), supp.z(), n.x(), n.y(), n.z(), FloatError.hitTmin(tmin), tmax);
        return Float.isNaN(t) ? Hit.No.get() : new PlaneHit(ray, obj, t);
    }

    @Override
    public void flatten(final GeometrySink sink) {
        sink.plane(supp.x(), supp.y(), supp.z(), n.x(), n.y(), n.z());
    }

    @Override
    public Hit hitAt(final Ray ray, final Obj obj, final int part, final float t, final float u, final float v) {
        return new PlaneHit(ray, obj, t);
    }

    private final class PlaneHit implements Hit {
        private final Ray ray;
        private final Obj obj;
        private final float t;
        /** The ray's point relative to the support point, then the projected point and its error bound. */
        private float[] local, surface;

        PlaneHit(final Ray ray, final Obj obj, final float t) {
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

        /**
         * The ray's point at the hit distance, as the course computes it (base + t·dir, in float), but
         * relative to the support point: far from the world origin, world coordinates would round the
         * checkerboard's edges by whole ulps of the offset. For a plane through the origin, as in the
         * course's scene, this is exactly the course's point.
         */
        private float[] local() {
            if (local == null) {
                final Point o = ray.base();
                final Vec3 d = ray.dir();
                final float[] q = new float[3];
                SurfaceKernel.planeLocal(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), t, supp.x(), supp.y(), supp.z(), q, 0);
                local = q;
            }
            return local;
        }

        /** The point projected onto the plane in double, which removes the error of its height. */
        private float[] surface() {
            if (surface == null) {
                final float[] q = local();
                final float[] f = new float[SurfaceKernel.SIZE];
                SurfaceKernel.planePoint(q[0], q[1], q[2], supp.x(), supp.y(), supp.z(), n.x(), n.y(), n.z(), f);
                surface = f;
            }
            return surface;
        }

        /** As the course's skeleton has it: the ray's point lifted along the plane's normal. */
        @Override
        public Point getPoint() {
            return FloatError.coursePoint(ray, t, n);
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
            return n;
        }

        @Override
        public Vec2 getUV() {
            final float[] q = local();
            return Util.planeUV(basis, Point.ORIGIN, new Point(q[0], q[1], q[2]));
        }

        @Override
        public Obj get() {
            return obj;
        }
    }

    /** Planes are equal when their Hesse forms are, however they were constructed. */
    @Override
    public int hashCode() {
        return 31 * n.hashCode() + Float.floatToIntBits(d == 0 ? 0 : d);
    }

    @Override
    public boolean equals(final Object obj) {
        if (!(obj instanceof Plane))
            return false;
        final Plane o = (Plane) obj;
        return n.equals(o.n) && Constants.isEqual(d, o.d);
    }

    @Override
    public String toString() {
        return "Plane[n=" + n + ", d=" + d + "]";
    }
}
