package raytracer.sampling;

/** Deterministic pseudo-random numbers from keys: the SplitMix64 finaliser, a bijection on longs. */
public final class Hash {

    private static final long GOLDEN = 0x9E3779B97F4A7C15L;

    private Hash() {
    }

    /** A well-mixed 64-bit value of z. */
    public static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    /**
     * The key of pixel (x, y) of a render whose seed has the key seedKey = {@link #mix}(seed):
     * distinct pixels and seeds get unrelated keys.
     */
    public static long pixel(final long seedKey, final int x, final int y) {
        return mix(seedKey + GOLDEN * (((long) y << 32) | (x & 0xFFFFFFFFL)));
    }

    /** The n-th value of the stream with this key. */
    public static long at(final long key, final int n) {
        return mix(key + GOLDEN * (n + 1L));
    }

    /** A whole number in [0, n) from the top 32 bits of h, by multiplication (Lemire), without a division. */
    public static int below(final long h, final int n) {
        return (int) (((h >>> 32) * n) >>> 32);
    }

    /** A float in [0, 1) on the 2⁻²⁴ grid, from the top 24 bits of h, so that 1 is never reached. */
    public static float unit(final long h) {
        return (h >>> 40) * 0x1p-24f;
    }

    /** Another float in [0, 1) from the same h: its bits 16 to 39, which {@link #unit} does not use. */
    public static float secondUnit(final long h) {
        return (h >>> 16 & 0xFFFFFF) * 0x1p-24f;
    }
}
