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

    protected abstract T create(float x, float y, float z, float w);

    /** Returns component i: 0 = x, 1 = y, 2 = z, 3 = w. */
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
                throw new IndexOutOfBoundsException("vector component index " + i + " is not in 0..3");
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

    public final T min(final T v) {
        return create(Math.min(x, v.x), Math.min(y, v.y), Math.min(z, v.z), Math.min(w, v.w));
    }

    public final T min(final T v, final T v2) {
        return create(Math.min(x, Math.min(v.x, v2.x)), Math.min(y, Math.min(v.y, v2.y)),
                Math.min(z, Math.min(v.z, v2.z)), Math.min(w, Math.min(v.w, v2.w)));
    }

    public final T max(final T v) {
        return create(Math.max(x, v.x), Math.max(y, v.y), Math.max(z, v.z), Math.max(w, v.w));
    }

    public final T max(final T v, final T v2) {
        return create(Math.max(x, Math.max(v.x, v2.x)), Math.max(y, Math.max(v.y, v2.y)),
                Math.max(z, Math.max(v.z, v2.z)), Math.max(w, Math.max(v.w, v2.w)));
    }

    /**
     * Hashes the exact float bits, as the course does. Because {@link #equals} tolerates EPS, two
     * vectors may be equal yet hash differently; only identical vectors are guaranteed the same hash.
     */
    @Override
    public final int hashCode() {
        int h = Float.floatToIntBits(x);
        h = 31 * h + Float.floatToIntBits(y);
        h = 31 * h + Float.floatToIntBits(z);
        return 31 * h + Float.floatToIntBits(w);
    }

    /**
     * Equal when of the same class and every component is within {@link Constants#EPS}; a vector with
     * a NaN component equals exactly the other vectors with a NaN component.
     */
    @Override
    public final boolean equals(final Object obj) {
        if (this == obj)
            return true;
        if (obj == null || obj.getClass() != getClass())
            return false;
        final Vec4<?, ?> o = (Vec4<?, ?>) obj;
        final boolean nan = isNan();
        if (nan || o.isNan())
            return nan == o.isNan();
        return Constants.isEqual(x, o.x) && Constants.isEqual(y, o.y) && Constants.isEqual(z, o.z)
                && Constants.isEqual(w, o.w);
    }
}
