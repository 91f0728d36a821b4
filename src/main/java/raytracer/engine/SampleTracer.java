package raytracer.engine;

import raytracer.kernel.ShadingKernel;
import raytracer.kernel.SurfaceKernel;
import raytracer.math.FloatError;

/**
 * One thread's tracer of an {@link EngineScene}: a ray in, a colour out, nothing allocated. It
 * computes what the course's classes compute for the same ray, in the same float operations and
 * order: the nearest hit (with the course's tie rule, see {@link Shapes}), the hit's surface from
 * {@link SurfaceKernel}, the course's shaders (colour, checkerboard, Phong with shadow rays from
 * {@link FloatError#offsetOrigin}), and the clamping wherever the course makes a {@code Color}. A ray
 * whose hit needs a foreign material is refused, and its caller shades it by the course's
 * own code.
 */
public final class SampleTracer {

    private final EngineScene scene;
    private final Shapes shapes;
    private final Materials materials;
    private final Query primary, shadow;
    private final float[] surface = new float[SurfaceKernel.SIZE], shading = new float[SurfaceKernel.SIZE];
    private final float[] local = new float[3], origin = new float[3], colour = new float[3], texel = new float[3];
    private boolean haveSurface, haveUV;
    /** The source of the primary ray's hit. */
    private int source;
    /** The colour of the last ray traced. */
    private float r, g, b;
    private long primaryRays, shadowRays;

    SampleTracer(final EngineScene scene) {
        this.scene = scene;
        this.shapes = scene.shapes;
        this.materials = scene.materials;
        this.primary = shapes.query();
        this.shadow = shapes.query();
    }

    /** Traces the camera's ray through image fractions (x, y); see {@link #trace}. */
    public boolean sample(final float x, final float y) {
        scene.camera.cast(x, y, primary);
        return shade();
    }

    /**
     * Traces the ray o + t·d (d of unit length) and shades what it hits; afterwards {@link #red()},
     * {@link #green()} and {@link #blue()} give the colour.
     *
     * @return false (and no colour) when the hit needs a shape or material the engine does not know
     */
    public boolean trace(final float ox, final float oy, final float oz, final float dx, final float dy,
            final float dz) {
        primary.set(ox, oy, oz, dx, dy, dz);
        return shade();
    }

    public float red() {
        return r;
    }

    public float green() {
        return g;
    }

    public float blue() {
        return b;
    }

    /** Camera rays traced to a colour so far. */
    public long primaryRays() {
        return primaryRays;
    }

    /** Shadow rays traced so far. */
    public long shadowRays() {
        return shadowRays;
    }

    /** The query of the nearest-hit searches (its test counts: {@link Query#COUNTING}). */
    public Query primaryQuery() {
        return primary;
    }

    /** The query of the shadow rays' searches. */
    public Query shadowQuery() {
        return shadow;
    }

    private boolean shade() {
        final Query q = primary;
        if (!shapes.nearest(q, 0, Float.POSITIVE_INFINITY, scene.cameraBins)) {
            primaryRays++;
            r = scene.backgroundR;
            g = scene.backgroundG;
            b = scene.backgroundB;
            return true;
        }
        source = shapes.source(q.kind, q.index);
        final int m = scene.sourceMaterial[source];
        if (materials.isForeign(m))
            return false;
        primaryRays++;
        haveSurface = false;
        haveUV = false;
        evaluate(m);
        return true;
    }

    private void evaluate(final int m) {
        switch (materials.kind(m)) {
            case Materials.COLOR:
                r = materials.param(m, 0);
                g = materials.param(m, 1);
                b = materials.param(m, 2);
                return;
            case Materials.CHECKER: {
                uv();
                evaluate(ShadingKernel.evenSquare(surface[SurfaceKernel.UV], surface[SurfaceKernel.UV + 1],
                        materials.param(m, 0)) ? materials.first(m) : materials.second(m));
                return;
            }
            case Materials.PHONG:
                phong(m);
                return;
            case Materials.TEXTURE:
                uv();
                ShadingKernel.texture(materials.table(m), materials.first(m), materials.second(m),
                        surface[SurfaceKernel.UV], surface[SurfaceKernel.UV + 1], materials.param(m, 0),
                        materials.param(m, 1), materials.param(m, 2), texel);
                r = texel[0];
                g = texel[1];
                b = texel[2];
                return;
            case Materials.BY_TRIANGLE: {
                final Query q = primary;
                if (q.kind != Kind.TRIANGLE)
                    throw new IllegalStateException("material " + m + " chooses by triangle, and a shape of kind "
                            + q.kind + " was hit");
                evaluate(materials.table(m)[shapes.part(q.kind, q.index)]);
                return;
            }
            default:
                throw new IllegalStateException("material " + m + " is of no kind the tracer shades: " + materials.kind(m));
        }
    }

    /**
     * ambient + Σ over unblocked lights with n·l > 0 of {@link ShadingKernel#addPhongLight}, as the
     * project's Phong computes it.
     */
    private void phong(final int m) {
        final float diffuse = materials.param(m, 3), specular = materials.param(m, 4),
                shininess = materials.param(m, 5);
        if (diffuse == 0 && specular == 0) {
            r = materials.param(m, 0);
            g = materials.param(m, 1);
            b = materials.param(m, 2);
            return;
        }
        evaluate(materials.first(m));
        final float br = r, bg = g, bb = b;
        // Set only now: the inner material may be a Phong of its own, using the same scratch colour.
        final float[] c = colour;
        c[0] = materials.param(m, 0);
        c[1] = materials.param(m, 1);
        c[2] = materials.param(m, 2);
        orient();
        final float px = surface[SurfaceKernel.POINT], py = surface[SurfaceKernel.POINT + 1],
                pz = surface[SurfaceKernel.POINT + 2];
        final float ex = surface[SurfaceKernel.ERROR], ey = surface[SurfaceKernel.ERROR + 1],
                ez = surface[SurfaceKernel.ERROR + 2];
        final float nx = this.nx, ny = this.ny, nz = this.nz, gx = this.gx, gy = this.gy, gz = this.gz;
        final float sx = this.sx, sy = this.sy, sz = this.sz;
        final Query q = primary;
        final float dx = q.dx(), dy = q.dy(), dz = q.dz();
        final float k = 2 * (dx * nx + dy * ny + dz * nz);
        final float rx = dx - k * nx, ry = dy - k * ny, rz = dz - k * nz;
        final float[] lights = scene.lights;
        for (int i = 0; i < lights.length; i += 6) {
            final float tx = lights[i] - px, ty = lights[i + 1] - py, tz = lights[i + 2] - pz;
            final float inv = 1 / SurfaceKernel.length(tx, ty, tz);
            final float lx = inv * tx, ly = inv * ty, lz = inv * tz;
            final float cos = nx * lx + ny * ly + nz * lz;
            if (!(cos > 0))
                continue;
            FloatError.offsetOrigin(sx, sy, sz, ex, ey, ez, gx, gy, gz, lx, ly, lz, origin, 0);
            final float distance = SurfaceKernel.length(lights[i] - origin[0], lights[i + 1] - origin[1],
                    lights[i + 2] - origin[2]);
            shadowRays++;
            if (shapes.any(shadow.set(origin[0], origin[1], origin[2], lx, ly, lz), 0, Math.nextDown(distance),
                    scene.lightBins[i / 6]))
                continue;
            ShadingKernel.addPhongLight(c, br, bg, bb, lights[i + 3], lights[i + 4], lights[i + 5], diffuse * cos,
                    specular, shininess, rx * lx + ry * ly + rz * lz);
        }
        r = c[0];
        g = c[1];
        b = c[2];
    }

    /** The hit's shading normal n, its surface's own normal g, both on the ray's side, and where shadow rays start. */
    private float nx, ny, nz, gx, gy, gz, sx, sy, sz;

    /**
     * The hit's normals and shadow start, as the course's hit reports them (getNormal,
     * getGeometricNormal, getShadowPoint): n differs from g where the triangle is smooth, both turn
     * to the ray's side where the source is two-sided (decided by g), and shadow rays of a smooth
     * triangle start from the point lifted toward its curved surface.
     */
    private void orient() {
        surface();
        final float[] s = surface;
        final Query q = primary;
        gx = s[SurfaceKernel.NORMAL];
        gy = s[SurfaceKernel.NORMAL + 1];
        gz = s[SurfaceKernel.NORMAL + 2];
        final boolean smooth = smooth();
        if (smooth)
            SurfaceKernel.smoothNormal(smoothNormals.normals, smoothA, smoothB, smoothC, q.u, q.v, gx, gy, gz, shading);
        final float[] n = smooth ? shading : s;
        nx = n[SurfaceKernel.NORMAL];
        ny = n[SurfaceKernel.NORMAL + 1];
        nz = n[SurfaceKernel.NORMAL + 2];
        if (scene.twoSided[source] && SurfaceKernel.facesAway(gx, gy, gz, q.dx(), q.dy(), q.dz())) {
            gx = -gx;
            gy = -gy;
            gz = -gz;
            nx = -nx;
            ny = -ny;
            nz = -nz;
        }
        sx = s[SurfaceKernel.POINT];
        sy = s[SurfaceKernel.POINT + 1];
        sz = s[SurfaceKernel.POINT + 2];
        if (smooth) {
            final int k = 9 * q.index;
            SurfaceKernel.shadowPoint(shapes.data(Kind.TRIANGLE), k, k + 3, k + 6, smoothNormals.normals, smoothA, smoothB,
                    smoothC, q.u, q.v, sx, sy, sz, nx, ny, nz, origin);
            sx = origin[0];
            sy = origin[1];
            sz = origin[2];
        }
    }

    /** A smooth triangle's corner normals, when {@link #smooth()} said so: the source's, at these offsets. */
    private CornerNormals smoothNormals;
    private int smoothA, smoothB, smoothC;

    /** Whether the primary hit is a smooth-shaded triangle; if so, where its corner normals are. */
    private boolean smooth() {
        final Query q = primary;
        final CornerNormals n = q.kind == Kind.TRIANGLE ? scene.normals[source] : null;
        if (n == null)
            return false;
        final int part = shapes.part(q.kind, q.index);
        if (!n.smooth(part))
            return false;
        smoothNormals = n;
        smoothA = 3 * n.corners[3 * part];
        smoothB = 3 * n.corners[3 * part + 1];
        smoothC = 3 * n.corners[3 * part + 2];
        return true;
    }

    /** The hit's point, its error bound and its normal, into surface (once per ray). */
    private void surface() {
        if (haveSurface)
            return;
        haveSurface = true;
        primary.kind.surface(shapes, primary, local, surface);
    }

    /** The hit's texture coordinates, into surface (once per ray). */
    private void uv() {
        if (haveUV)
            return;
        haveUV = true;
        final Query q = primary;
        // A textured triangle's coordinates are its corners' texture coordinates, interpolated.
        final CornerTextures t = q.kind == Kind.TRIANGLE ? scene.textures[source] : null;
        if (t != null) {
            final int part = shapes.part(q.kind, q.index);
            if (t.textured(part)) {
                SurfaceKernel.triangleUV(t.textures, 2 * t.corners[3 * part], 2 * t.corners[3 * part + 1],
                        2 * t.corners[3 * part + 2], q.u, q.v, surface);
                return;
            }
        }
        final Kind kind = q.kind;
        if (kind.uvFromNormal)
            surface();
        kind.uv(shapes, q, local, surface);
    }
}
