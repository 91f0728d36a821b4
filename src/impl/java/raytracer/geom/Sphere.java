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
class Sphere extends BBoxedPrimitive {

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

        /** The ray's point projected onto the sphere in double: c + r·(p − c)/|p − c|. */
        @Override
        public Point getPoint() {
            if (point == null) {
                final Point o = ray.base();
                final Vec3 d = ray.dir();
                final double x = o.x() + (double) t * d.x() - c.x(), y = o.y() + (double) t * d.y() - c.y(),
                        z = o.z() + (double) t * d.z() - c.z();
                final double scale = r / Math.sqrt(x * x + y * y + z * z);
                point = new Point((float) (c.x() + x * scale), (float) (c.y() + y * scale), (float) (c.z() + z * scale));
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
            if (normal == null)
                normal = ray.eval(t).sub(c).normalized();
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
