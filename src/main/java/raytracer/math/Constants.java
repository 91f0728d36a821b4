package raytracer.math;

/**
 * The course's tolerance for comparing values: two floats are "equal" when they differ by at most
 * {@link #EPS}, and a float is "zero" when its magnitude is at most EPS.
 *
 * <p>This tolerance is for comparisons that users and tests make (equality of vectors, a zero normal,
 * a parallel ray). Intersection kernels do not use it to accept or reject hits: they reason about
 * floating-point error instead, see {@link FloatError}.
 */
public class Constants {

    /** The absolute tolerance used for equality and zero tests. */
    public static final float EPS = 0.00001f;

    public Constants() {
    }

    public static final boolean isZero(final float f) {
        return -EPS <= f && f <= EPS;
    }

    public static final boolean isEqual(final float f, final float s) {
        return isEqual(f, s, EPS);
    }

    /** Whether |f − s| ≤ eps; equal infinities differ by NaN, so (as in the course) they are not equal. */
    public static final boolean isEqual(final float f, final float s, final float eps) {
        return Math.abs(f - s) <= eps;
    }
}
