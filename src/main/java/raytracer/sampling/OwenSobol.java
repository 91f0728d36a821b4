package raytracer.sampling;

/**
 * The first two dimensions of the Sobol sequence, each Owen-scrambled by a seed (the hash-based
 * nested uniform scramble of Laine and Karras, as Burley, "Practical Hash-based Owen Scrambling",
 * 2020, uses it). The first 2ᵐ points of a scrambled sequence stratify the unit square in every
 * way a (0, m, 2)-net does, and each point on its own is uniformly distributed, so any prefix of a
 * pixel's samples is an unbiased, well-spread estimate; that is what adaptive sampling needs.
 */
public final class OwenSobol {

    /** Generator matrix columns of dimension 1 (polynomial x + 1): v₀ = 2³¹, vₖ = vₖ₋₁ ⊕ (vₖ₋₁ ≫ 1). */
    private static final int[] DIMENSION_1 = new int[32];
    static {
        int v = 1 << 31;
        for (int k = 0; k < 32; k++) {
            DIMENSION_1[k] = v;
            v ^= v >>> 1;
        }
    }

    private OwenSobol() {
    }

    /**
     * The first n points of the plain sequence, dimensions 0 and 1 interleaved, each a binary
     * fraction with its bits reversed: the form {@link #scrambleReversed} takes, which spares a
     * reversal per coordinate.
     */
    public static int[] reversedPoints(final int n) {
        final int[] p = new int[2 * n];
        for (int k = 0; k < n; k++) {
            p[2 * k] = Integer.reverse(sobol(k, 0));
            p[2 * k + 1] = Integer.reverse(sobol(k, 1));
        }
        return p;
    }

    /** The 32-bit scrambling seed of a 64-bit key. */
    public static int seed(final long key) {
        return (int) key ^ (int) (key >>> 32);
    }

    /**
     * The binary fraction whose bits reversed are given, Owen-scrambled with seed (its bits in
     * order): each bit is flipped or not by a hash of the bits above it. The Laine–Karras
     * permutation does this for the bits below each bit, hence the reversed input.
     */
    public static int scrambleReversed(final int reversedBits, final int seed) {
        return Integer.reverse(laineKarras(reversedBits, seed));
    }

    /** The binary fraction's top 24 bits as a float in [0, 1). */
    public static float unit(final int bits) {
        return (bits >>> 8) * 0x1p-24f;
    }

    /** Coordinate dim of point index of the plain sequence, as a 32-bit binary fraction. */
    static int sobol(final int index, final int dim) {
        return dim == 0 ? Integer.reverse(index) : dimension1(index);
    }

    private static int dimension1(int index) {
        int x = 0;
        for (int k = 0; index != 0; k++, index >>>= 1)
            if ((index & 1) != 0)
                x ^= DIMENSION_1[k];
        return x;
    }

    /** Flips each bit of x or not by a hash of the bits below it and the seed. */
    private static int laineKarras(int x, final int seed) {
        x += seed;
        x ^= x * 0x6C50B47C;
        x ^= x * 0xB82F1E52;
        x ^= x * 0xC7AFE638;
        x ^= x * 0x8D22F6E6;
        return x;
    }
}
