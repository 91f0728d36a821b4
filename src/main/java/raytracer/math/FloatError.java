package raytracer.math;

/**
 * The project's single policy for floating-point error in geometry, after pbrt (Pharr, Jakob and
 * Humphreys, "Physically Based Rendering", 4th ed., section 6.8).
 *
 * <p>Intersection kernels never accept or reject a hit with a tuned epsilon. Instead:
 * <ul>
 * <li>kernels bound their rounding error with {@link #gamma(int)}, the bound
 * γ<sub>n</sub> = n·u / (1 − n·u) on n chained float operations (u = 2<sup>−24</sup>), where a
 * decision depends on it (box tests widen their interval by it), or compute in double where float
 * would cancel (sphere and plane distances, triangle distances);</li>
 * <li>every hit's point on the surface ({@code Hit.getSurfacePoint()}) comes with a per-coordinate
 * bound on its error ({@code Hit.getPointError()}), derived from how the point was reconstructed on
 * the surface;</li>
 * <li>a ray that leaves a surface starts from {@link #offsetOrigin}: the hit point moved along the
 * geometric normal just past that error bound, so it lies on the side the ray leaves to and the
 * ray cannot hit the surface it starts from; no fixed distance is involved at any scale.</li>
 * </ul>
 * Two fixed distances remain, both the course's, both kept for code written for the course:
 * <ul>
 * <li>{@link #MIN_HIT_DISTANCE}: the course's triangle accepts a hit only at a distance of at
 * least {@link Constants#EPS}, and so do all of this project's shapes. Shadow rays written for the
 * course start at {@code getPoint()}, a hair off their own surface; with the lift below, this rule
 * keeps them from hitting it again.</li>
 * <li>{@link #COURSE_LIFT}: the course's triangle reports {@code getPoint()} lifted off its surface
 * by 10<sup>−4</sup> along its normal, the course's Plane and Sphere skeletons hand students the
 * same, and students' Phong shaders start their shadow rays there; this project's hits do the same
 * ({@link #coursePoint}). The project's own shading starts its rays from the point on the surface
 * ({@code Hit.getSurfacePoint()}) with the offset above instead.</li>
 * </ul>
 * Otherwise {@link Constants#EPS} is what the course uses it for: tolerant equality in user-facing
 * comparisons.
 */
public final class FloatError {

    /** Half an ulp of 1: the relative error of one correctly rounded float operation. */
    public static final float UNIT_ROUNDOFF = 0x1p-24f;

    /**
     * The relative error assumed for a hit point of unknown origin (a user's own primitive), about
     * 256 float roundings of its coordinates: generous for a point computed as base + t·dir.
     */
    private static final float ASSUMED_RELATIVE_ERROR = 256 * UNIT_ROUNDOFF;

    /** The smallest distance at which any of the project's shapes reports a hit: the course triangle's rule. */
    public static final float MIN_HIT_DISTANCE = Constants.EPS;

    /** How far the course's hits lift {@code getPoint()} off the surface, along the hit's normal. */
    public static final float COURSE_LIFT = 0.0001f;

    private FloatError() {
    }

    /** The lower end of a search for the project's shapes asked for hits in [tmin, …]: never below {@link #MIN_HIT_DISTANCE}. */
    public static float hitTmin(final float tmin) {
        return Math.max(tmin, MIN_HIT_DISTANCE);
    }

    /**
     * The point a course hit reports at distance t along the ray with unit normal n:
     * {@code ray.eval(t) + n·10^−4}, rounded as the course's triangle rounds it.
     */
    public static Point coursePoint(final Ray ray, final float t, final Vec3 n) {
        return ray.eval(t).add(n.scale(COURSE_LIFT));
    }

    /** Bound on the relative error of n chained float operations. */
    public static float gamma(final int n) {
        final float nu = n * UNIT_ROUNDOFF;
        return nu / (1 - nu);
    }

    /**
     * Generous bound on the relative error of a short double computation (32 roundings): negligible
     * beside float rounding except where the result is far smaller than its inputs.
     */
    private static final double DOUBLE_RELATIVE_ERROR = 0x1p-48;

    /**
     * The error bound of a point computed on the surface in double and rounded to float: half an ulp
     * of each coordinate, plus the double computation's error relative to the magnitudes m of its
     * inputs (per coordinate).
     */
    public static Vec3 roundedFromDouble(final Point p, final double mx, final double my, final double mz) {
        return new Vec3(bound(p.x(), mx), bound(p.y(), my), bound(p.z(), mz));
    }

    /** One coordinate of {@link #roundedFromDouble}: the bound for coordinate c with input magnitude m. */
    public static float bound(final float c, final double m) {
        return (float) (gamma(1) * (double) Math.abs(c) + DOUBLE_RELATIVE_ERROR * m) + Float.MIN_VALUE;
    }

    /** The error bound assumed for a hit point whose computation is unknown. */
    public static Vec3 assumedError(final Point p) {
        final float e = ASSUMED_RELATIVE_ERROR;
        return new Vec3(e * Math.abs(p.x()) + Float.MIN_NORMAL, e * Math.abs(p.y()) + Float.MIN_NORMAL,
                e * Math.abs(p.z()) + Float.MIN_NORMAL);
    }

    /**
     * The origin for a ray leaving a surface at p in direction dir: p moved along the normal n (to the
     * side dir points to) by the error bound's extent along n, then rounded one more ulp outwards.
     *
     * @param p     a point on the surface
     * @param error per-coordinate bound on the distance of p from the exact surface point
     * @param n     the geometric normal (any orientation)
     * @param dir   the direction the new ray will take
     */
    public static Point offsetOrigin(final Point p, final Vec3 error, final Vec3 n, final Vec3 dir) {
        final float[] o = new float[3];
        offsetOrigin(p.x(), p.y(), p.z(), error.x(), error.y(), error.z(), n.x(), n.y(), n.z(), dir.x(), dir.y(),
                dir.z(), o, 0);
        return new Point(o[0], o[1], o[2]);
    }

    /** {@link #offsetOrigin(Point, Vec3, Vec3, Vec3)} on plain numbers, into {@code out[at .. at+2]}. */
    public static void offsetOrigin(final float px, final float py, final float pz, final float ex, final float ey,
            final float ez, final float nx, final float ny, final float nz, final float dx, final float dy,
            final float dz, final float[] out, final int at) {
        final float side = nx * dx + ny * dy + nz * dz < 0 ? -1 : 1;
        final float d = side * (Math.abs(nx) * ex + Math.abs(ny) * ey + Math.abs(nz) * ez);
        out[at] = away(px + d * nx, side * nx);
        out[at + 1] = away(py + d * ny, side * ny);
        out[at + 2] = away(pz + d * nz, side * nz);
    }

    /**
     * Rounds c one ulp further in the direction the origin moves along this axis, so that neither the
     * rounding of the sum nor a zero error bound leaves it on the surface.
     */
    private static float away(final float c, final float direction) {
        return direction > 0 ? Math.nextUp(c) : direction < 0 ? Math.nextDown(c) : c;
    }
}
