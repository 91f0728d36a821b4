package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.kernel.SurfaceKernel;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/**
 * A hit on the triangle whose vertices start at v[a], v[b], v[c]: distance t, barycentric weights
 * (s, r) of the second and third vertex as texture coordinates, the course's point (the ray's point
 * lifted 10<sup>−4</sup> along the triangle's own normal, {@link FloatError#coursePoint}) and the
 * point on the triangle interpolated from the vertices ({@link #getSurfacePoint()}). A
 * smooth-shaded triangle also has corner normals, at n[na], n[nb], n[nc]: its {@link #getNormal()}
 * is then their interpolation, and its {@link #getGeometricNormal()} the triangle's own. The arrays
 * are read, not copied, so they must not change.
 */
public final class TriangleHit implements Hit {

    private final Ray ray;
    private final Obj obj;
    private final float t, s, r;
    private final float[] v;
    private final int a, b, c;
    /** Corner normals, or null for flat shading. */
    private final float[] n;
    private final int na, nb, nc;
    private Vec3 normal, shadingNormal;
    private Point coursePoint;
    /** Point and error bound, computed together on first use. */
    private float[] surface;

    public TriangleHit(final Ray ray, final Obj obj, final float t, final float s, final float r, final float[] v,
            final int a, final int b, final int c, final Vec3 normal) {
        this(ray, obj, t, s, r, v, a, b, c, normal, null, 0, 0, 0);
    }

    /** A hit whose normal is computed from the vertices when asked for. */
    public TriangleHit(final Ray ray, final Obj obj, final float t, final float s, final float r, final float[] v,
            final int a, final int b, final int c) {
        this(ray, obj, t, s, r, v, a, b, c, null, null, 0, 0, 0);
    }

    /** A smooth-shaded hit, with corner normals at n[na], n[nb], n[nc]. */
    public TriangleHit(final Ray ray, final Obj obj, final float t, final float s, final float r, final float[] v,
            final int a, final int b, final int c, final float[] n, final int na, final int nb, final int nc) {
        this(ray, obj, t, s, r, v, a, b, c, null, n, na, nb, nc);
    }

    private TriangleHit(final Ray ray, final Obj obj, final float t, final float s, final float r, final float[] v,
            final int a, final int b, final int c, final Vec3 normal, final float[] n, final int na, final int nb,
            final int nc) {
        this.ray = ray;
        this.obj = obj;
        this.t = t;
        this.s = s;
        this.r = r;
        this.v = v;
        this.a = a;
        this.b = b;
        this.c = c;
        this.normal = normal;
        this.n = n;
        this.na = na;
        this.nb = nb;
        this.nc = nc;
    }

    /** The course's triangle normal of the vertices at v[a], v[b], v[c]: ((c − a) × (b − a)) normalised. */
    public static Vec3 normal(final float[] v, final int a, final int b, final int c) {
        final float[] n = new float[SurfaceKernel.SIZE];
        SurfaceKernel.triangleNormal(v, a, b, c, n);
        return vector(n, SurfaceKernel.NORMAL);
    }

    @Override
    public boolean hits() {
        return true;
    }

    @Override
    public float getParameter() {
        return t;
    }

    private float[] surface() {
        if (surface == null) {
            final float[] f = new float[SurfaceKernel.SIZE];
            SurfaceKernel.trianglePoint(v, a, b, c, s, r, f);
            surface = f;
        }
        return surface;
    }

    /** The course's point: the ray's point at the distance, lifted along the triangle's own normal. */
    @Override
    public Point getPoint() {
        if (coursePoint == null)
            coursePoint = FloatError.coursePoint(ray, t, getGeometricNormal());
        return coursePoint;
    }

    /** The barycentric combination of the vertices, in double, so it lies on the triangle's plane. */
    @Override
    public Point getSurfacePoint() {
        return point(surface(), SurfaceKernel.POINT);
    }

    @Override
    public Vec3 getPointError() {
        return vector(surface(), SurfaceKernel.ERROR);
    }

    /** The point at f[at .. at+2]: a kernel's result as the course's value. */
    static Point point(final float[] f, final int at) {
        return new Point(f[at], f[at + 1], f[at + 2]);
    }

    /** The vector at f[at .. at+2]: a kernel's result as the course's value. */
    static Vec3 vector(final float[] f, final int at) {
        return new Vec3(f[at], f[at + 1], f[at + 2]);
    }

    /** The shading normal: the corners' interpolated where the triangle is smooth, else the triangle's own. */
    @Override
    public Vec3 getNormal() {
        if (n == null)
            return getGeometricNormal();
        if (shadingNormal == null) {
            final Vec3 g = getGeometricNormal();
            final float[] f = new float[SurfaceKernel.SIZE];
            SurfaceKernel.smoothNormal(n, na, nb, nc, s, r, g.x(), g.y(), g.z(), f);
            shadingNormal = vector(f, SurfaceKernel.NORMAL);
        }
        return shadingNormal;
    }

    /** The course's triangle normal, ((c − a) × (b − a)) normalised. */
    @Override
    public Vec3 getGeometricNormal() {
        if (normal == null)
            normal = normal(v, a, b, c);
        return normal;
    }

    @Override
    public Point getShadowPoint() {
        return shadowPoint(getNormal());
    }

    /**
     * Where rays toward lights start when the surface is seen from the side of the shading normal
     * side: the point itself for a flat triangle, lifted toward the curved surface for a smooth one.
     */
    public Point shadowPoint(final Vec3 side) {
        if (n == null)
            return getSurfacePoint();
        final float[] f = surface();
        final float[] out = new float[SurfaceKernel.SIZE];
        SurfaceKernel.shadowPoint(v, a, b, c, n, na, nb, nc, s, r, f[SurfaceKernel.POINT], f[SurfaceKernel.POINT + 1],
                f[SurfaceKernel.POINT + 2], side.x(), side.y(), side.z(), out);
        return point(out, SurfaceKernel.POINT);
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
