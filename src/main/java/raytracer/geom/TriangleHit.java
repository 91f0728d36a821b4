package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/**
 * A hit on a triangle whose vertices are v[i..i+8]: distance t, barycentric weights (s, r) of the
 * second and third vertex as texture coordinates, and a point interpolated from the vertices (not
 * taken from the ray).
 */
public final class TriangleHit implements Hit {

    private final Obj obj;
    private final float t, s, r;
    private final float[] v;
    private final int i;
    private final Vec3 normal;
    private Point point;

    public TriangleHit(final Obj obj, final float t, final float s, final float r, final float[] v, final int i,
            final Vec3 normal) {
        this.obj = obj;
        this.t = t;
        this.s = s;
        this.r = r;
        this.v = v;
        this.i = i;
        this.normal = normal;
    }

    /** The course's triangle normal: ((c − a) × (b − a)) normalised. */
    public static Vec3 normal(final float[] v, final int i) {
        final Vec3 u = new Vec3(v[i + 3] - v[i], v[i + 4] - v[i + 1], v[i + 5] - v[i + 2]);
        final Vec3 w = new Vec3(v[i + 6] - v[i], v[i + 7] - v[i + 1], v[i + 8] - v[i + 2]);
        return w.cross(u).normalized();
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
        return (float) (w * v[i + k] + s * (double) v[i + 3 + k] + r * (double) v[i + 6 + k]);
    }

    @Override
    public Vec3 getPointError() {
        return FloatError.roundedFromDouble(getPoint(), magnitude(0), magnitude(1), magnitude(2));
    }

    private double magnitude(final int k) {
        return Math.abs(v[i + k]) + Math.abs(v[i + 3 + k]) + Math.abs(v[i + 6 + k]);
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
