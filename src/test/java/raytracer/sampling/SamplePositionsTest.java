package raytracer.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

class SamplePositionsTest {

    private static final int X_RES = 40, Y_RES = 30;

    @ParameterizedTest
    @ValueSource(ints = { 1, 2, 3, 5 })
    void course_positions_areSampleGridsBitForBit(final int s) {
        final SamplePositions p = new SamplePositions(SamplePattern.COURSE, 1, X_RES, Y_RES, s, 16, 8, false);
        final SampleGrid grid = new SampleGrid(X_RES, Y_RES, s, 16, 8);

        for (int y = 0; y < 3; y++, p.nextRow(), grid.nextRow())
            for (int x = 0; x < 4; x++, p.nextPixel(), grid.nextPixel())
                for (int j = 0, k = 0; j < s; j++)
                    for (int i = 0; i < s; i++, k++) {
                        assertEquals(Float.floatToIntBits(grid.x(i)), Float.floatToIntBits(p.x(k)));
                        assertEquals(Float.floatToIntBits(grid.y(j)), Float.floatToIntBits(p.y(k)));
                    }
    }

    @Test
    void sobol_progressive_positionsAreTheScrambledSequencesPointsInOrder() {
        // The reference, written out: point k of the pixel's Owen-scrambled sequence, in the course's pixel.
        final int s = 3, n = s * s;
        final int[] points = OwenSobol.reversedPoints(n);
        final SamplePositions p = new SamplePositions(SamplePattern.SOBOL, 5, X_RES, Y_RES, s, 4, 6, true);
        for (int y = 6; y < 8; y++, p.nextRow())
            for (int x = 4; x < 4 + X_RES - 4; x++, p.nextPixel()) {
                final long key = Hash.pixel(Hash.mix(5), x, y);
                final int seed0 = OwenSobol.seed(Hash.at(key, 0)), seed1 = OwenSobol.seed(Hash.at(key, 1));
                // Asked for from the last one down: each is placed as if all had been.
                for (int k = n - 1; k >= 0; k--) {
                    final float u = OwenSobol.unit(OwenSobol.scrambleReversed(points[2 * k], seed0));
                    final float v = OwenSobol.unit(OwenSobol.scrambleReversed(points[2 * k + 1], seed1));
                    assertEquals(Float.floatToIntBits((float) ((x - 0.5 + u) * (1.0 / X_RES))), Float.floatToIntBits(p.x(k)));
                    assertEquals(Float.floatToIntBits((float) ((y - 0.5 + v) * (1.0 / Y_RES))), Float.floatToIntBits(p.y(k)));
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

        for (int a = 0; a <= 4; a++) {
            final int cols = 1 << a, rows = 1 << (4 - a);
            final boolean[] hit = new boolean[16];
            for (int k = 0; k < 16; k++) {
                final int c = (int) ((p.x(k) * X_RES - 7 + 0.5) * cols) * rows + (int) ((p.y(k) * Y_RES - 2 + 0.5) * rows);
                assertFalse(hit[c], cols + " x " + rows + " cells: cell " + c + " twice");
                hit[c] = true;
            }
        }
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
