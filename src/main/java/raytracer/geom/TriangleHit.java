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
 * is then their interpolation, and its {@link #getGeometricNormal()} the triangle's own. A triangle
 * of a mesh with texture coordinates ({@code vt}) at t[ta], t[tb], t[tc] reports their interpolation
 * as {@link #getUV()}, and every triangle of a mesh its number there ({@link #part()}). The arrays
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
    /** Corner texture coordinates, or null for the barycentric ones. */
    private final float[] tex;
    private final int ta, tb, tc, part;
    private Vec3 normal, shadingNormal;
    private Point coursePoint;
    /** Point and error bound, computed together on first use. */
    private float[] surface;

    public TriangleHit(final Ray ray, final Obj obj, final float t, final float s, final float r, final float[] v,
            final int a, final int b, final int c, final Vec3 normal) {
        this(ray, obj, t, s, r, v, a, b, c, normal, null, 0, 0, 0, null, 0, 0, 0, -1);
    }

    /**
     * A hit on triangle number part of a mesh, its normal computed from the vertices when asked for:
     * smooth-shaded with corner normals at n[na], n[nb], n[nc] (n null: flat), with texture
     * coordinates at tex[ta], tex[tb], tex[tc] (tex null: the barycentric ones).
     */
    public TriangleHit(final Ray ray, final Obj obj, final float t, final float s, final float r, final float[] v,
            final int a, final int b, final int c, final float[] n, final int na, final int nb, final int nc,
            final float[] tex, final int ta, final int tb, final int tc, final int part) {
        this(ray, obj, t, s, r, v, a, b, c, null, n, na, nb, nc, tex, ta, tb, tc, part);
    }

    private TriangleHit(final Ray ray, final Obj obj, final float t, final float s, final float r, final float[] v,
            final int a, final int b, final int c, final Vec3 normal, final float[] n, final int na, final int nb,
            final int nc, final float[] tex, final int ta, final int tb, final int tc, final int part) {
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
        this.tex = tex;
        this.ta = ta;
        this.tb = tb;
        this.tc = tc;
        this.part = part;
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

    /** The texture coordinates: the corners' interpolated where the mesh has them, else the barycentric weights. */
    @Override
    public Vec2 getUV() {
        if (tex == null)
            return new Vec2(s, r);
        final float[] f = new float[SurfaceKernel.SIZE];
        SurfaceKernel.triangleUV(tex, ta, tb, tc, s, r, f);
        return new Vec2(f[SurfaceKernel.UV], f[SurfaceKernel.UV + 1]);
    }

    /** The triangle's number in its mesh; −1 for a triangle of its own. */
    public int part() {
        return part;
    }

    @Override
    public Obj get() {
        return obj;
    }
}
