package raytracer.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

@Tag("project")
class SamplePositionsTest {

    private static final int X_RES = 40, Y_RES = 30;

    /**
     * Where every step of the course's float arithmetic is exact (sizes and supersampling powers of
     * two), its positions are the course's formula, ((x + (i − s/2)/s) / xRes, (y + (j − s/2)/s) / yRes),
     * exactly, sample (i, j) at k = j·s + i.
     */
    @ParameterizedTest
    @ValueSource(ints = { 1, 2, 4, 8 })
    void course_powersOfTwo_areTheCoursesFormulaExactly(final int s) {
        final int xRes = 64, yRes = 32, sx = 16, sy = 8;
        final SamplePositions p = new SamplePositions(SamplePattern.COURSE, 1, xRes, yRes, s, sx, sy, false);

        for (int y = sy; y < sy + 3; y++, p.nextRow())
            for (int x = sx; x < sx + 4; x++, p.nextPixel())
                for (int j = 0, k = 0; j < s; j++)
                    for (int i = 0; i < s; i++, k++) {
                        assertEquals((x + (i - s / 2.0) / s) / xRes, p.x(k), 0, "x of sample " + k);
                        assertEquals((y + (j - s / 2.0) / s) / yRes, p.y(k), 0, "y of sample " + k);
                    }
    }

    /**
     * Elsewhere the course's sums of float steps round: each position is the formula's within the
     * rounding of the sums that reach it (a few ulps of the image fraction per step), and a pixel's
     * samples still go left to right, top to bottom, and stay inside its stretch of the grid.
     */
    @ParameterizedTest
    @ValueSource(ints = { 1, 2, 3, 5 })
    void course_otherSizes_areTheCoursesFormulaWithinItsRounding(final int s) {
        final int sx = 16, sy = 8, pixels = 20;
        final SamplePositions p = new SamplePositions(SamplePattern.COURSE, 1, X_RES, Y_RES, s, sx, sy, false);

        for (int y = sy; y < sy + 2; y++, p.nextRow()) {
            float previousRowEnd = Float.NEGATIVE_INFINITY;
            for (int x = sx; x < sx + pixels; x++, p.nextPixel()) {
                final int steps = x - sx + s + 1;
                for (int j = 0, k = 0; j < s; j++)
                    for (int i = 0; i < s; i++, k++) {
                        final double wantX = (x + (i - s / 2.0) / s) / X_RES, wantY = (y + (j - s / 2.0) / s) / Y_RES;
                        assertEquals(wantX, p.x(k), 2 * steps * Math.ulp(1f), "x of sample " + k + " of pixel " + x);
                        assertEquals(wantY, p.y(k), 2 * steps * Math.ulp(1f), "y of sample " + k + " of pixel " + x);
                        if (i > 0)
                            assertTrue(p.x(k) > p.x(k - 1), "sample " + k + " right of the one before");
                        if (j > 0)
                            assertTrue(p.y(k) > p.y(k - s), "sample " + k + " below the one above");
                    }
                assertTrue(p.x(0) > previousRowEnd, "pixel " + x + " starts right of the pixel before");
                previousRowEnd = p.x(s - 1);
            }
        }
    }

    /**
     * Progressive Sobol samples come in the scrambled sequence's order, whose every prefix of 2ᵐ
     * points is a (0, m, 2)-net: for each way of cutting the pixel into 2ᵐ equal rectangles, one
     * point in each. With s = 3 the sequence's first eight points are such a net and the ninth lies
     * in the pixel too.
     */
    @ParameterizedTest
    @ValueSource(ints = { 3, 4 })
    void sobol_progressive_everyPowerOfTwoPrefixIsANet(final int s) {
        final SamplePositions p = new SamplePositions(SamplePattern.SOBOL, 5, X_RES, Y_RES, s, 4, 6, true);
        for (int y = 6; y < 8; y++, p.nextRow())
            for (int x = 4; x < X_RES; x++, p.nextPixel())
                for (int m = 0; 1 << m <= s * s; m++)
                    assertNet(p, x, y, m);
    }

    /** Whether the first 2ᵐ samples of pixel (px, py) hold one point in each elementary rectangle of the pixel. */
    private static void assertNet(final SamplePositions p, final int px, final int py, final int m) {
        for (int a = 0; a <= m; a++) {
            final int cols = 1 << a, rows = 1 << (m - a);
            final boolean[] hit = new boolean[1 << m];
            for (int k = 0; k < 1 << m; k++) {
                final int c = (int) ((p.x(k) * X_RES - px + 0.5) * cols) * rows + (int) ((p.y(k) * Y_RES - py + 0.5) * rows);
                assertFalse(hit[c], "pixel " + px + ", " + py + ", first " + (1 << m) + " samples in " + cols + " x " + rows
                        + " cells: cell " + c + " twice");
                hit[c] = true;
            }
        }
    }

    /** Samples asked for last first, then the rest: each pixel's positions as asked for in order. */
    @ParameterizedTest
    @EnumSource(SamplePattern.class)
    void x_askedForOutOfOrderOrInPart_isWhatInOrderGives(final SamplePattern pattern) {
        for (final boolean progressive : new boolean[] { false, true })
            for (final int s : new int[] { 3, 4 }) {
                final SamplePositions inOrder = new SamplePositions(pattern, 7, X_RES, Y_RES, s, 2, 3, progressive);
                final SamplePositions lastFirst = new SamplePositions(pattern, 7, X_RES, Y_RES, s, 2, 3, progressive);
                final SamplePositions inPart = new SamplePositions(pattern, 7, X_RES, Y_RES, s, 2, 3, progressive);
                for (int y = 0; y < 2; y++, inOrder.nextRow(), lastFirst.nextRow(), inPart.nextRow())
                    for (int x = 0; x < 3; x++, inOrder.nextPixel(), lastFirst.nextPixel(), inPart.nextPixel()) {
                        final int n = s * s;
                        final float[] expected = new float[2 * n];
                        for (int k = 0; k < n; k++) {
                            expected[2 * k] = inOrder.x(k);
                            expected[2 * k + 1] = inOrder.y(k);
                        }
                        assertEquals(Float.floatToIntBits(expected[2 * n - 1]), Float.floatToIntBits(lastFirst.y(n - 1)));
                        for (int k = 0; k < n; k++) {
                            assertEquals(Float.floatToIntBits(expected[2 * k]), Float.floatToIntBits(lastFirst.x(k)));
                            assertEquals(Float.floatToIntBits(expected[2 * k + 1]), Float.floatToIntBits(lastFirst.y(k)));
                        }
                        // An adaptive pixel takes a few; the next pixel's are still its own.
                        for (int k = 0; k < 1 + (x + y) % 3; k++)
                            assertEquals(Float.floatToIntBits(expected[2 * k]), Float.floatToIntBits(inPart.x(k)));
                    }
            }
    }

    @Test
    void course_progressive_visitsEveryCellOnceAndSpreadsItsFirstFour() {
        final int s = 4;
        final SamplePositions p = new SamplePositions(SamplePattern.COURSE, 1, X_RES, Y_RES, s, 0, 0, true);

        final int[] cells = new int[s * s];
        for (int k = 0; k < s * s; k++)
            cells[k] = cellOf(p, k, 0, 0, s);
        final int[] sorted = cells.clone();
        Arrays.sort(sorted);
        for (int c = 0; c < s * s; c++)
            assertEquals(c, sorted[c]);
        final boolean[] quadrant = new boolean[4];
        for (int k = 0; k < 4; k++)
            quadrant[(cells[k] % s) / 2 + 2 * ((cells[k] / s) / 2)] = true;
        assertArrayEquals(new boolean[] { true, true, true, true }, quadrant);
    }

    @ParameterizedTest
    @EnumSource(value = SamplePattern.class, names = "COURSE", mode = EnumSource.Mode.EXCLUDE)
    void randomised_samples_stayInsideTheCoursePixel(final SamplePattern pattern) {
        final SamplePositions p = new SamplePositions(pattern, 3, X_RES, Y_RES, 5, 10, 20, false);

        for (int x = 10; x < 14; x++, p.nextPixel())
            for (int k = 0; k < p.count(); k++) {
                final double u = p.x(k) * X_RES - x, v = p.y(k) * Y_RES - 20;
                assertTrue(u >= -0.5 && u < 0.5 && v >= -0.5 && v < 0.5, "sample " + k + " at " + u + ", " + v);
            }
    }

    @Test
    void jitter_everyCellHoldsOneSample() {
        final int s = 6;
        final SamplePositions p = new SamplePositions(SamplePattern.JITTER, 9, X_RES, Y_RES, s, 3, 4, false);

        final boolean[] hit = new boolean[s * s];
        for (int k = 0; k < s * s; k++) {
            final int c = cellOf(p, k, 3, 4, s);
            assertFalse(hit[c], "cell " + c + " twice");
            hit[c] = true;
        }
    }

    @ParameterizedTest
    @EnumSource(value = SamplePattern.class, names = "COURSE", mode = EnumSource.Mode.EXCLUDE)
    void randomised_notProgressive_comeCellByCellRowByRow(final SamplePattern pattern) {
        final int s = 4;
        final SamplePositions p = new SamplePositions(pattern, 2, X_RES, Y_RES, s, 5, 6, false);

        for (int k = 0; k < s * s; k++)
            assertEquals(k, cellOf(p, k, 5, 6, s), "sample " + k);
    }

    @Test
    void jitter_progressive_visitsEveryCellOnceInASpreadOrder() {
        final int s = 4;
        final SamplePositions p = new SamplePositions(SamplePattern.JITTER, 2, X_RES, Y_RES, s, 5, 6, true);

        final boolean[] hit = new boolean[s * s], quadrant = new boolean[4];
        for (int k = 0; k < s * s; k++) {
            final int c = cellOf(p, k, 5, 6, s);
            assertFalse(hit[c], "cell " + c + " twice");
            hit[c] = true;
            if (k < 4)
                quadrant[(c % s) / 2 + 2 * ((c / s) / 2)] = true;
        }
        assertArrayEquals(new boolean[] { true, true, true, true }, quadrant);
    }

    @Test
    void sobol_sixteenSamples_stratifyThePixelAsANet() {
        final SamplePositions p = new SamplePositions(SamplePattern.SOBOL, 5, X_RES, Y_RES, 4, 7, 2, false);

        assertNet(p, 7, 2, 4);
    }

    @ParameterizedTest
    @EnumSource(value = SamplePattern.class, names = "COURSE", mode = EnumSource.Mode.EXCLUDE)
    void randomised_positions_dependOnThePixelNotTheWorkUnit(final SamplePattern pattern) {
        // Pixel (18, 9) reached from a work unit at (16, 8) and from one at (0, 0).
        final SamplePositions near = new SamplePositions(pattern, 4, X_RES, Y_RES, 3, 16, 8, false);
        final SamplePositions far = new SamplePositions(pattern, 4, X_RES, Y_RES, 3, 0, 0, false);
        near.nextRow();
        near.nextPixel();
        near.nextPixel();
        for (int y = 0; y < 9; y++)
            far.nextRow();
        for (int x = 0; x < 18; x++)
            far.nextPixel();

        for (int k = 0; k < 9; k++) {
            assertEquals(far.x(k), near.x(k));
            assertEquals(far.y(k), near.y(k));
        }
    }

    @ParameterizedTest
    @EnumSource(value = SamplePattern.class, names = "COURSE", mode = EnumSource.Mode.EXCLUDE)
    void randomised_otherSeed_movesTheSamples(final SamplePattern pattern) {
        final SamplePositions a = new SamplePositions(pattern, 1, X_RES, Y_RES, 2, 0, 0, false);
        final SamplePositions b = new SamplePositions(pattern, 2, X_RES, Y_RES, 2, 0, 0, false);

        assertTrue(a.x(0) != b.x(0) || a.y(0) != b.y(0));
    }

    @Test
    void byId_unknownName_listsTheNames() {
        final IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> SamplePattern.byId("halton"));

        assertEquals("unknown sampler 'halton' (course, jitter or sobol)", e.getMessage());
    }

    /** The s × s cell of pixel (px, py) that sample k lies in, row by row. */
    private static int cellOf(final SamplePositions p, final int k, final int px, final int py, final int s) {
        final int i = (int) Math.floor((p.x(k) * X_RES - px + 0.5) * s + 1e-4);
        final int j = (int) Math.floor((p.y(k) * Y_RES - py + 0.5) * s + 1e-4);
        return j * s + i;
    }
}
