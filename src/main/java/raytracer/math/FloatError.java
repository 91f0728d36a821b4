package raytracer.math;

/**
 * The project's single policy for floating-point error in geometry.
 *
 * <p>Intersection kernels never accept or reject a hit with a tuned epsilon. Instead:
 * <ul>
 * <li>kernels bound their rounding error with {@link #gamma(int)} (the classic bound
 * γ<sub>n</sub> = n·u / (1 − n·u) on n successive float operations, u = 2<sup>−24</sup>, as in pbrt)
 * where a decision depends on it: box tests widen their far distance, the triangle test requires
 * the distance to be provably positive;</li>
 * <li>hit points are reconstructed from the surface (barycentric interpolation, projection onto the
 * sphere or plane), so their error is a few ulps of their own magnitude, not of the ray's length;</li>
 * <li>a ray that leaves a surface starts from {@link #offsetOrigin}, which moves the point along the
 * geometric normal by far more than that error (Wächter and Binder, "A Fast and Robust Method for
 * Avoiding Self-Intersection", Ray Tracing Gems, 2019).</li>
 * </ul>
 * {@link Constants#EPS} remains what the course uses it for: tolerant equality in user-facing
 * comparisons.
 */
public final class FloatError {

    /** Half an ulp of 1: the relative error of one correctly rounded float operation. */
    public static final float UNIT_ROUNDOFF = 0x1p-24f;

    /**
     * Ulps the origin moves per unit of normal component. A reconstructed hit point is within a few
     * ulps of the surface; 256 leaves a wide margin and still moves the point by only ~1.5e-5 of its
     * magnitude.
     */
    private static final int OFFSET_ULPS = 256;

    /** Near the origin ulps get tiny (and denormal); below this magnitude a fixed offset applies. */
    private static final float NEAR_ORIGIN = 1.0f / 32;

    /** The fixed offset near the origin, per unit of normal component. */
    private static final float NEAR_ORIGIN_OFFSET = 1.0f / 65536;

    private FloatError() {
    }

    /** Bound on the relative error of n chained float operations. */
    public static float gamma(final int n) {
        final float nu = n * UNIT_ROUNDOFF;
        return nu / (1 - nu);
    }

    /**
     * Moves a surface point off its surface to the side that {@code dir} points to, so that a ray
     * from the result towards {@code dir} cannot hit that surface again at the start.
     *
     * @param p   a point on the surface, accurate to a few ulps of its own magnitude
     * @param n   the surface's geometric normal (any orientation; unit length is not required)
     * @param dir the direction the new ray will take
     */
    public static Point offsetOrigin(final Point p, final Vec3 n, final Vec3 dir) {
        final float side = n.dot(dir) < 0 ? -1 : 1;
        return new Point(offset(p.x(), side * n.x()), offset(p.y(), side * n.y()),
                offset(p.z(), side * n.z()));
    }

    /** Moves the coordinate c along the normal component nc, in ulps or, near zero, absolutely. */
    static float offset(final float c, final float nc) {
        if (Math.abs(c) < NEAR_ORIGIN)
            return c + NEAR_ORIGIN_OFFSET * nc;
        final int ulps = (int) (OFFSET_ULPS * nc);
        // Adding to the bit pattern moves a positive value up and a negative one down, so the
        // sign of the step must follow the sign of c for the point to move along +nc.
        final int bits = Float.floatToRawIntBits(c) + (c < 0 ? -ulps : ulps);
        return Float.intBitsToFloat(bits);
    }
}
