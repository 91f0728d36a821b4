package raytracer.math;

/**
 * An immutable four-component float vector, the common base of {@link Vec3}, {@link Point},
 * {@link Color} and {@link Vec2}.
 *
 * @param <T> the type the operations return
 * @param <A> the type of the second operand of the additive operations (a point moves by a vector)
 */
public abstract class Vec4<T extends Vec4<?, ?>, A extends Vec4<?, ?>> {

    protected final float x, y, z, w;

    protected Vec4(final float x, final float y, final float z, final float w) {
        this.x = x;
        this.y = y;
        this.z = z;
        this.w = w;
    }

    /** A copy of v's components (the course's editions from 2020 on have this constructor). */
    protected Vec4(final T v) {
        this(v.x, v.y, v.z, v.w);
    }

    protected abstract T create(float x, float y, float z, float w);

    /**
     * Returns component i: 0 = x, 1 = y, 2 = z, 3 = w.
     *
     * @throws IllegalArgumentException for any other index, as the course's does
     */
    public final float get(final int i) {
        switch (i) {
            case 0:
                return x;
            case 1:
                return y;
            case 2:
                return z;
            case 3:
                return w;
            default:
                throw new IllegalArgumentException("vector component index " + i + " is not in 0..3");
        }
    }

    public final float x() {
        return x;
    }

    public final float y() {
        return y;
    }

    public final float z() {
        return z;
    }

    public final float w() {
        return w;
    }

    public final boolean isNan() {
        return Float.isNaN(x) || Float.isNaN(y) || Float.isNaN(z) || Float.isNaN(w);
    }

    public final boolean isInfinity() {
        return Float.isInfinite(x) || Float.isInfinite(y) || Float.isInfinite(z) || Float.isInfinite(w);
    }

    public final boolean isFinite() {
        return !isNan() && !isInfinity();
    }

    /** Returns 1 if component i is negative, else 0: the index of the far slab along that axis. */
    public final int isNeg(final int i) {
        return get(i) < 0 ? 1 : 0;
    }

    public final float dot(final float vx, final float vy, final float vz, final float vw) {
        return x * vx + y * vy + z * vz + w * vw;
    }

    public final float dot(final Vec4<?, ?> v) {
        return dot(v.x, v.y, v.z, v.w);
    }

    /** The dot product of the xyz parts only. */
    public final float dot(final Vec3 v) {
        return x * v.x + y * v.y + z * v.z;
    }

    /** this + r·b */
    public final T combine(final float r, final A b) {
        return create(x + r * b.x, y + r * b.y, z + r * b.z, w + r * b.w);
    }

    /** s·this + r·b */
    public final T combine(final float s, final float r, final A b) {
        return create(s * x + r * b.x, s * y + r * b.y, s * z + r * b.z, s * w + r * b.w);
    }

    /** r·this + (1 − r)·b */
    public final T blend(final float r, final A b) {
        return combine(r, 1 - r, b);
    }

    public final T scale(final float r) {
        return create(r * x, r * y, r * z, r * w);
    }

    public final T add(final A b) {
        return create(x + b.x, y + b.y, z + b.z, w + b.w);
    }

    public final T sub(final A b) {
        return create(x - b.x, y - b.y, z - b.z, w - b.w);
    }

    /** The component-wise product. */
    public final T mul(final A b) {
        return create(x * b.x, y * b.y, z * b.z, w * b.w);
    }

    /** The running mean: if this is the mean of n samples, returns the mean including sample b. */
    public final T avg(final A b, final int n) {
        return blend(n / (n + 1.0f), b);
    }

    /** The component-wise inverse 1/x. */
    public final T inv() {
        return create(1.0f / x, 1.0f / y, 1.0f / z, 1.0f / w);
    }

    public final T neg() {
        return create(-x, -y, -z, -w);
    }

    @Override
    public String toString() {
        return String.format("[%f %f %f %f]", x, y, z, w);
    }

    /** The mean of this and v. */
    public final T avg(final T v) {
        return create((x + v.x) * 0.5f, (y + v.y) * 0.5f, (z + v.z) * 0.5f, (w + v.w) * 0.5f);
    }

    /** The mean of this, v and v2. */
    public final T avg(final T v, final T v2) {
        final float third = 1.0f / 3;
        return create((x + v.x + v2.x) * third, (y + v.y + v2.y) * third, (z + v.z + v2.z) * third,
                (w + v.w + v2.w) * third);
    }

    /*
     * min and max keep this vector's component unless the other one is strictly smaller (larger), as
     * the course's do: of 0.0 and -0.0 the first stays, and a NaN in the other vector is ignored.
     */

    public final T min(final T v) {
        return create(lower(x, v.x), lower(y, v.y), lower(z, v.z), lower(w, v.w));
    }

    public final T min(final T v, final T v2) {
        return create(lower(lower(x, v.x), v2.x), lower(lower(y, v.y), v2.y), lower(lower(z, v.z), v2.z),
                lower(lower(w, v.w), v2.w));
    }

    public final T max(final T v) {
        return create(higher(x, v.x), higher(y, v.y), higher(z, v.z), higher(w, v.w));
    }

    public final T max(final T v, final T v2) {
        return create(higher(higher(x, v.x), v2.x), higher(higher(y, v.y), v2.y), higher(higher(z, v.z), v2.z),
                higher(higher(w, v.w), v2.w));
    }

    private static float lower(final float kept, final float other) {
        return other < kept ? other : kept;
    }

    private static float higher(final float kept, final float other) {
        return other > kept ? other : kept;
    }

    /**
     * The course's hash: the components' float bits combined by exclusive or. Because
     * {@link #equals} tolerates EPS, two vectors may be equal yet hash differently; only identical
     * vectors are guaranteed the same hash.
     */
    @Override
    public final int hashCode() {
        return Float.floatToIntBits(x) ^ Float.floatToIntBits(y) ^ Float.floatToIntBits(z) ^ Float.floatToIntBits(w)
                ^ 0x75CA01D3;
    }

    /**
     * The course's equality: any two vectors (of any of the four classes) whose components are
     * pairwise within {@link Constants#EPS} of each other; a vector with a NaN component equals
     * exactly the vectors with a NaN component. Infinite components are never within EPS of each
     * other ({@link Constants#isEqual}), so {@code Vec3.INF} does not equal itself.
     */
    @Override
    public final boolean equals(final Object obj) {
        if (!(obj instanceof Vec4))
            return false;
        final Vec4<?, ?> o = (Vec4<?, ?>) obj;
        final boolean nan = isNan();
        if (nan || o.isNan())
            return nan == o.isNan();
        return Constants.isEqual(o.x, x) && Constants.isEqual(o.y, y) && Constants.isEqual(o.z, z)
                && Constants.isEqual(o.w, w);
    }
}
