package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.kernel.TriangleKernel;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * A triangle with vertices a, b, c. Its normal is ((c − a) × (b − a)) normalised, and the texture
 * coordinates of a hit are its barycentric weights (s, t) of b and c.
 */
class Triangle extends BBoxedPrimitive implements FlatPrimitive {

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
        this.vertices = new float[] { a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z() };
        this.normal = TriangleHit.normal(vertices, 0, 3, 6);
    }

    @Override
    public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        final Point o = ray.base();
        final Vec3 d = ray.dir();
        final float[] out = new float[3];
        if (!TriangleKernel.intersect(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), vertices, 0, tmin, tmax,
                out))
            return Hit.No.get();
        return hitAt(ray, obj, 0, out[TriangleKernel.T], out[TriangleKernel.U], out[TriangleKernel.V]);
    }

    @Override
    public void flatten(final GeometrySink sink) {
        sink.triangle(vertices[0], vertices[1], vertices[2], vertices[3], vertices[4], vertices[5], vertices[6],
                vertices[7], vertices[8]);
    }

    @Override
    public Hit hitAt(final Ray ray, final Obj obj, final int part, final float t, final float u, final float v) {
        return new TriangleHit(obj, t, u, v, vertices, 0, 3, 6, normal);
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
