package raytracer.pixels;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.compile.Tracer;
import raytracer.sampling.SamplePattern;

@Tag("project")
class PixelLoopTest {

    /** A sampler that gives one colour everywhere, or black left of x = 0 (the course grid of a 1-pixel image spans −½ … ½), and counts its samples. */
    private static final class Counting implements Tracer {
        final boolean edge;
        long samples;

        Counting(final boolean edge) {
            this.edge = edge;
        }

        @Override
        public void sample(final float x, final float y, final float[] rgb, final int at) {
            samples++;
            final float v = edge && x < 0 ? 0 : 0.5f;
            rgb[at] = rgb[at + 1] = rgb[at + 2] = v;
        }

        @Override
        public long primaryRays() {
            return samples;
        }

        @Override
        public long shadowRays() {
            return 0;
        }
    }

    private static Counting run(final StopRule stop, final boolean edge, final int s) {
        final Counting c = new Counting(edge);
        new PixelLoop(new Sampling(SamplePattern.COURSE, 1, stop), 1, 1, s).linear(c, 0, 0, 1, 1);
        return c;
    }

    @Test
    void linear_allSamples_takesEverySample() {
        assertEquals(25, run(StopRule.ALL, true, 5).samples);
    }

    @Test
    void linear_cornersOnAFlatPixel_takesOnlyTheFour() {
        assertEquals(4, run(new StopRule.Corners(0.01f), false, 5).samples);
    }

    @Test
    void linear_cornersAcrossAnEdge_takesEverySample() {
        assertEquals(25, run(new StopRule.Corners(0.01f), true, 5).samples);
    }

    @Test
    void linear_errorBelowOnAFlatPixel_stopsAtTheMinimum() {
        assertEquals(6, run(new StopRule.ErrorBelow(1, 6), false, 8).samples);
    }

    @Test
    void linear_flatPixel_isTheColourUnderEveryRule() {
        final float[] expected = { 0.5f, 0.5f, 0.5f };
        for (final StopRule stop : new StopRule[] { StopRule.ALL, new StopRule.Corners(0.01f),
                new StopRule.ErrorBelow(1, 4) }) {
            final float[] rgb = new PixelLoop(new Sampling(SamplePattern.COURSE, 1, stop), 3, 2, 4)
                    .linear(new Counting(false), 0, 0, 3, 2);
            for (int p = 0; p < 6; p++)
                assertArrayEquals(expected, new float[] { rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2] }, stop.toString());
        }
    }

    @Test
    void sampling_cornerRuleOffTheCoursesGrid_throws() {
        assertThrows(IllegalArgumentException.class,
                () -> new Sampling(SamplePattern.SOBOL, 1, new StopRule.Corners(0.01f)));
    }

    @Test
    void errorBelow_outOfRange_throws() {
        assertThrows(IllegalArgumentException.class, () -> new StopRule.ErrorBelow(256, 4));
        assertThrows(IllegalArgumentException.class, () -> new StopRule.ErrorBelow(Float.NaN, 4));
        assertThrows(IllegalArgumentException.class, () -> new StopRule.ErrorBelow(1, 1));
    }
}
