package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.kernel.SphereKernel;
import raytracer.math.Constants;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/** A sphere; a ray sees only its nearer intersection, so a ray starting inside sees nothing. */
class Sphere extends BBoxedPrimitive implements FlatPrimitive {

    private final Point c;
    private final float r;

    Sphere(final Point c, final float r) {
        super(BBox.create(c.sub(new Vec3(r, r, r)), c.add(new Vec3(r, r, r))));
        this.c = c;
        this.r = r;
    }

    @Override
    public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        final Point o = ray.base();
        final Vec3 d = ray.dir();
        final float t = SphereKernel.intersect(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), c.x(), c.y(), c.z(), r,
                tmin, tmax);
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
        private Vec3 normal;
        private Point point;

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

        /** The ray's point relative to the centre, in double, and its length. */
        private double[] radial() {
            final Point o = ray.base();
            final Vec3 d = ray.dir();
            final double x = (double) o.x() - c.x() + (double) t * d.x(), y = (double) o.y() - c.y() + (double) t * d.y(),
                    z = (double) o.z() - c.z() + (double) t * d.z();
            return new double[] { x, y, z, Math.sqrt(x * x + y * y + z * z) };
        }

        /** The ray's point projected onto the sphere: c + r·(p − c)/|p − c|. */
        @Override
        public Point getPoint() {
            if (point == null) {
                final double[] v = radial();
                final double scale = r / v[3];
                point = new Point((float) (c.x() + v[0] * scale), (float) (c.y() + v[1] * scale),
                        (float) (c.z() + v[2] * scale));
            }
            return point;
        }

        @Override
        public Vec3 getPointError() {
            return FloatError.roundedFromDouble(getPoint(), Math.abs(c.x()) + r, Math.abs(c.y()) + r,
                    Math.abs(c.z()) + r);
        }

        @Override
        public Vec3 getNormal() {
            if (normal == null) {
                final double[] v = radial();
                normal = new Vec3((float) (v[0] / v[3]), (float) (v[1] / v[3]), (float) (v[2] / v[3]));
            }
            return normal;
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
