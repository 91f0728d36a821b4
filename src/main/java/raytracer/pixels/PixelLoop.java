package raytracer.pixels;

import raytracer.compile.Tracer;
import raytracer.math.Color;
import raytracer.pixels.StopRule.Corners;
import raytracer.pixels.StopRule.ErrorBelow;
import raytracer.sampling.SamplePositions;

/**
 * The pixels of a work unit as linear colours, each the running mean {@code avg(c, n)} of the
 * samples its {@link StopRule} takes, clamped as the course's colours are.
 */
public final class PixelLoop {

    private final Sampling sampling;
    private final int xRes, yRes, superSample;

    public PixelLoop(final Sampling sampling, final int xRes, final int yRes, final int superSample) {
        this.sampling = sampling;
        this.xRes = xRes;
        this.yRes = yRes;
        this.superSample = superSample;
    }

    /** The w × h pixels from (sx, sy) as three floats (r, g, b in [0, 1]) each, row-major. */
    public float[] linear(final Tracer tracer, final int sx, final int sy, final int w, final int h) {
        final float[] rgb = new float[3 * w * h];
        final float[] samples = new float[3 * 5];
        final StopRule stop = sampling.stop();
        final SamplePositions positions = new SamplePositions(sampling.pattern(), sampling.seed(), xRes, yRes,
                superSample, sx, sy, stop.progressive());
        for (int y = 0; y < h; y++, positions.nextRow())
            for (int x = 0; x < w; x++, positions.nextPixel()) {
                final int at = 3 * (y * w + x);
                if (stop instanceof ErrorBelow e)
                    errorDriven(e, tracer, positions, samples, rgb, at);
                else if (stop instanceof Corners c && superSample >= 3)
                    cornerRule(c, tracer, positions, samples, rgb, at);
                else
                    all(tracer, positions, samples, rgb, at);
            }
        return rgb;
    }

    /** Where the four corner samples go in the scratch array, then the current sample. */
    private static final int CORNERS = 0, CURRENT = 12;

    /** The running mean of all the pixel's samples, into out[at .. at+2]. */
    private static void all(final Tracer tracer, final SamplePositions positions, final float[] samples,
            final float[] out, final int at) {
        out[at] = out[at + 1] = out[at + 2] = 0;
        for (int k = 0; k < positions.count(); k++) {
            tracer.sample(positions.x(k), positions.y(k), samples, CURRENT);
            accumulate(out, at, k, samples, CURRENT);
        }
    }

    /** The corner rule, on the course's grid (row by row). */
    private void cornerRule(final Corners rule, final Tracer tracer, final SamplePositions positions,
            final float[] samples, final float[] out, final int at) {
        final int s = superSample, last = s * s - 1;
        for (int c = 0; c < 4; c++)
            tracer.sample(positions.x(corner(c, s)), positions.y(corner(c, s)), samples, CORNERS + 3 * c);
        if (cornerSpread(samples) <= rule.threshold()) {
            mean(samples, CORNERS, 4, out, at);
            return;
        }
        out[at] = out[at + 1] = out[at + 2] = 0;
        for (int k = 0, c = 0; k <= last; k++) {
            if (c < 4 && k == corner(c, s)) {
                accumulate(out, at, k, samples, CORNERS + 3 * c++);
            } else {
                tracer.sample(positions.x(k), positions.y(k), samples, CURRENT);
                accumulate(out, at, k, samples, CURRENT);
            }
        }
    }

    /** The sample number of corner c of an s × s grid, row by row: top left, top right, bottom left, bottom right. */
    private static int corner(final int c, final int s) {
        return (c >> 1) * s * (s - 1) + (c & 1) * (s - 1);
    }

    /**
     * The samples of an {@link ErrorBelow} rule: the running mean as {@link #all} takes it, and beside
     * it the channels' variances (Welford's update, in double), looked at after the minimum count and
     * after each batch.
     */
    private static void errorDriven(final ErrorBelow rule, final Tracer tracer, final SamplePositions positions,
            final float[] samples, final float[] out, final int at) {
        out[at] = out[at + 1] = out[at + 2] = 0;
        final int total = positions.count();
        final double maxVariance = square(rule.levels() / 255.0);
        double mr = 0, mg = 0, mb = 0, sr = 0, sg = 0, sb = 0;
        int n = 0;
        for (int next = Math.min(rule.minSamples(), total);; next = Math.min(total, n + ErrorBelow.BATCH)) {
            for (; n < next; n++) {
                tracer.sample(positions.x(n), positions.y(n), samples, CURRENT);
                accumulate(out, at, n, samples, CURRENT);
                final double r = samples[CURRENT], g = samples[CURRENT + 1], b = samples[CURRENT + 2];
                final double dr = r - mr, dg = g - mg, db = b - mb;
                mr += dr / (n + 1);
                mg += dg / (n + 1);
                mb += db / (n + 1);
                sr += dr * (r - mr);
                sg += dg * (g - mg);
                sb += db * (b - mb);
            }
            // The variance of the mean, s² / n, with s² = sum / (n − 1).
            final double worst = Math.max(sr, Math.max(sg, sb)) / ((n - 1.0) * n);
            if (n >= total || worst < maxVariance)
                return;
        }
    }

    private static double square(final double x) {
        return x * x;
    }

    /** The running mean of count colours stored from samples[from]. */
    private static void mean(final float[] samples, final int from, final int count, final float[] out, final int at) {
        out[at] = out[at + 1] = out[at + 2] = 0;
        for (int n = 0; n < count; n++)
            accumulate(out, at, n, samples, from + 3 * n);
    }

    /**
     * Adds the colour at samples[c] to the mean of n colours at mean[at]: the course's
     * {@code Color.avg(c, n)}, blend(n / (n + 1), c), clamped as a Color is.
     */
    private static void accumulate(final float[] mean, final int at, final int n, final float[] samples, final int c) {
        final float w = n / (n + 1.0f), v = 1 - w;
        mean[at] = Color.clamp(w * mean[at] + v * samples[c]);
        mean[at + 1] = Color.clamp(w * mean[at + 1] + v * samples[c + 1]);
        mean[at + 2] = Color.clamp(w * mean[at + 2] + v * samples[c + 2]);
    }

    /** The largest difference between two of the four corner colours in one channel. */
    private static float cornerSpread(final float[] samples) {
        float spread = 0;
        for (int c = 0; c < 3; c++) {
            float lo = 1, hi = 0;
            for (int k = 0; k < 4; k++) {
                lo = Math.min(lo, samples[CORNERS + 3 * k + c]);
                hi = Math.max(hi, samples[CORNERS + 3 * k + c]);
            }
            spread = Math.max(spread, hi - lo);
        }
        return spread;
    }
}
