package raytracer.sampling;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class OwenSobolTest {

    @Test
    void sobol_firstPoints_areTheKnownSequence() {
        final double[] d0 = { 0, 0.5, 0.25, 0.75, 0.125 }, d1 = { 0, 0.5, 0.75, 0.25, 0.625 };
        for (int k = 0; k < d0.length; k++) {
            assertEquals(d0[k], fraction(OwenSobol.sobol(k, 0)), "dimension 0, point " + k);
            assertEquals(d1[k], fraction(OwenSobol.sobol(k, 1)), "dimension 1, point " + k);
        }
    }

    @Test
    void sobol_dimensionOne_isPascalsMatrixModTwo() {
        for (int k = 0; k < 1 << 14; k++)
            assertEquals(pascal(k), OwenSobol.sobol(k, 1), "point " + k);
    }

    @Test
    void scrambleReversed_anySeed_firstPowerOfTwoPointsFormANet() {
        for (long seed = 1; seed <= 50; seed++)
            for (int m = 0; m <= 8; m++)
                assertTrue(isNet(m, Hash.mix(seed), Hash.mix(~seed)), "seed " + seed + ", 2^" + m + " points");
    }

    @Test
    void scrambleReversed_differentSeeds_giveDifferentPoints() {
        assertNotEquals(point(3, 0, 1), point(3, 0, 2));
    }

    @Test
    void unit_valuesStayBelowOne() {
        for (int k = 0; k < 4096; k++) {
            final float x = point(k, 1, 0xFFFF_FFFF_FFFF_FFFFL);
            assertTrue(x >= 0 && x < 1, "point " + k + ": " + x);
        }
    }

    @Test
    void scrambleReversed_isABijectionOnTheTopBits() {
        // An Owen scramble maps each of the 2^8 leading-bit prefixes to a distinct one.
        final boolean[] seen = new boolean[256];
        for (int prefix = 0; prefix < 256; prefix++) {
            final int out = OwenSobol.scrambleReversed(Integer.reverse(prefix << 24), 12345) >>> 24;
            assertTrue(!seen[out], "prefix " + prefix + " collides");
            seen[out] = true;
        }
    }

    /** Coordinate dim of scrambled point index, made as SamplePositions makes a pixel's. */
    private static float point(final int index, final int dim, final long seed) {
        return OwenSobol.unit(OwenSobol.scrambleReversed(Integer.reverse(OwenSobol.sobol(index, dim)), OwenSobol.seed(seed)));
    }

    private static double fraction(final int bits) {
        return Integer.toUnsignedLong(bits) / 0x1p32;
    }

    /** Dimension 1 of the Sobol sequence written out another way: bit r of the fraction is Σ C(c, r)·kc mod 2. */
    private static int pascal(final int k) {
        int x = 0;
        for (int row = 0; row < 32; row++) {
            int bit = 0;
            for (int col = row; col < 32; col++)
                if ((k >> col & 1) != 0 && binomialOdd(col, row))
                    bit ^= 1;
            x |= bit << (31 - row);
        }
        return x;
    }

    /** Whether C(n, k) is odd: Lucas' theorem, k's bits a subset of n's. */
    private static boolean binomialOdd(final int n, final int k) {
        return (k & ~n) == 0;
    }

    /** Whether the first 2^m points put exactly one point in every elementary interval of area 2^-m. */
    private static boolean isNet(final int m, final long seed0, final long seed1) {
        final int n = 1 << m;
        for (int a = 0; a <= m; a++) {
            final int cols = 1 << a, rows = 1 << (m - a);
            final boolean[] hit = new boolean[n];
            for (int k = 0; k < n; k++) {
                final int cell = (int) (point(k, 0, seed0) * cols) * rows
                        + (int) (point(k, 1, seed1) * rows);
                if (hit[cell])
                    return false;
                hit[cell] = true;
            }
        }
        return true;
    }
}
