package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.kernel.TriangleKernel;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/**
 * A triangle with vertices a, b, c. Its normal is ((c − a) × (b − a)) normalised, and the texture
 * coordinates of a hit are its barycentric weights (s, t) of b and c.
 */
class Triangle extends BBoxedPrimitive {

    private final Point a;
    private final Vec3 u, v;
    private final Vec3 normal;
    /** a, b, c packed as the kernel reads them. */
    private final float[] vertices;

    public Triangle(final Point a, final Point b, final Point c) {
        super(BBox.create(a.min(b, c), a.max(b, c)));
        this.a = a;
        this.u = b.sub(a);
        this.v = c.sub(a);
        this.normal = v.cross(u).normalized();
        this.vertices = new float[] { a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z() };
    }

    @Override
    public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        final Point o = ray.base();
        final Vec3 d = ray.dir();
        final float[] out = new float[3];
        if (!TriangleKernel.intersect(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), vertices, 0, tmin, tmax,
                out))
            return Hit.No.get();
        return new TriangleHit(obj, out[TriangleKernel.T], out[TriangleKernel.U], out[TriangleKernel.V]);
    }

    /** A hit on this triangle; its point is interpolated from the vertices, not taken from the ray. */
    private final class TriangleHit implements Hit {
        private final Obj obj;
        private final float t, s, r;
        private Point point;

        TriangleHit(final Obj obj, final float t, final float s, final float r) {
            this.obj = obj;
            this.t = t;
            this.s = s;
            this.r = r;
        }

        @Override
        public boolean hits() {
            return true;
        }

        @Override
        public float getParameter() {
            return t;
        }

        /** The barycentric combination of the vertices, in double, so it lies on the triangle's plane. */
        @Override
        public Point getPoint() {
            if (point == null) {
                final double w = 1.0 - s - r;
                point = new Point(combine(w, 0), combine(w, 1), combine(w, 2));
            }
            return point;
        }

        private float combine(final double w, final int k) {
            return (float) (w * vertices[k] + s * (double) vertices[3 + k] + r * (double) vertices[6 + k]);
        }

        @Override
        public Vec3 getPointError() {
            return FloatError.roundedFromDouble(getPoint(), magnitude(0), magnitude(1), magnitude(2));
        }

        private double magnitude(final int k) {
            return Math.abs(vertices[k]) + Math.abs(vertices[3 + k]) + Math.abs(vertices[6 + k]);
        }

        @Override
        public Vec3 getNormal() {
            return normal;
        }

        @Override
        public Vec2 getUV() {
            return new Vec2(s, r);
        }

        @Override
        public Obj get() {
            return obj;
        }
    }

    @Override
    public int hashCode() {
        return 31 * (31 * a.hashCode() + u.hashCode()) + v.hashCode();
    }

    @Override
    public boolean equals(final Object other) {
        if (!(other instanceof Triangle))
            return false;
        final Triangle o = (Triangle) other;
        return a.equals(o.a) && u.equals(o.u) && v.equals(o.v);
    }

    @Override
    public String toString() {
        return "Triangle[" + a + ", " + a.add(u) + ", " + a.add(v) + "]";
    }
}
