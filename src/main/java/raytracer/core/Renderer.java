package raytracer.core;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.function.Supplier;

import raytracer.compile.CompiledScene;
import raytracer.compile.Sampler;
import raytracer.compile.SearchTests;
import raytracer.math.Color;

/**
 * Renders a scene into pixels, a rectangle (a {@link Work} unit) at a time so that rectangles can be
 * rendered in parallel.
 *
 * <p>By default the scene is compiled once, at the first render, and its samples are traced and
 * shaded by the engine ({@link Engine#COMPILED}), which gives exactly the course's pixels; samples
 * that reach a shader or object of the user's own are shaded by that code. {@link Engine#COURSE}
 * renders every sample through the scene's own {@code hit} and shaders, as the course did. A scene
 * must not change while a renderer uses it.
 *
 * <p>Each pixel averages superSample² primary rays with the running mean {@code avg(c, n)}, clamped
 * as the course's colours are. By default they lie on the course's grid ({@link SampleGrid});
 * {@link #sampler} chooses another {@link SamplePattern}, {@link #adaptive} and
 * {@link #errorAdaptive} take fewer samples where a pixel does not need them.
 */
public class Renderer {

    /** How samples are traced and shaded. */
    public enum Engine {
        /** Through the scene's own {@code hit} and shaders, object by object, as the course's renderer does. */
        COURSE,
        /** Through the scene compiled for the engine ({@link CompiledScene}), where possible. */
        COMPILED
    }

    private final Scene scene;
    private final int xRes, yRes, superSample;
    private final Engine engine;
    private final Sampling sampling;
    private volatile Supplier<Sampler> samplers;
    private final ThreadLocal<Sampler> sampler = ThreadLocal.withInitial(this::newSampler);
    /** Every thread's sampler, for the ray counts. */
    private final List<Sampler> made = new ArrayList<>();

    /**
     * Where the samples go and how many are taken. cornerThreshold: below this spread of the corner
     * samples a pixel takes no more (negative: off); maxError: the standard error, in 0–255 levels,
     * at which a pixel stops taking samples (negative: off), after at least minSamples.
     */
    private record Sampling(SamplePattern pattern, long seed, float cornerThreshold, float maxError, int minSamples) {
        static final Sampling COURSE = new Sampling(SamplePattern.COURSE, DEFAULT_SEED, -1, -1, 0);
    }

    public Renderer(final Scene scene, final int xRes, final int yRes, final int superSample) {
        this(scene, xRes, yRes, superSample, Engine.COMPILED);
    }

    public Renderer(final Scene scene, final int xRes, final int yRes, final int superSample, final Engine engine) {
        this(scene, xRes, yRes, superSample, engine, Sampling.COURSE);
    }

    private Renderer(final Scene scene, final int xRes, final int yRes, final int superSample, final Engine engine,
            final Sampling sampling) {
        if (scene == null)
            throw new IllegalArgumentException("the scene is null");
        if (xRes <= 0 || yRes <= 0)
            throw new IllegalArgumentException("the resolution " + xRes + "x" + yRes + " is not positive");
        if (superSample <= 0)
            throw new IllegalArgumentException("the supersampling " + superSample + " is not positive");
        if (engine == null)
            throw new IllegalArgumentException("the engine is null");
        if (sampling.cornerThreshold >= 0 && sampling.pattern != SamplePattern.COURSE)
            throw new IllegalArgumentException("the corner rule (adaptive) needs the course's grid, not the "
                    + sampling.pattern.id() + " sampler; errorAdaptive works with every sampler");
        if (sampling.cornerThreshold >= 0 && sampling.maxError >= 0)
            throw new IllegalArgumentException("adaptive (the corner rule) and errorAdaptive exclude each other");
        this.scene = scene;
        this.xRes = xRes;
        this.yRes = yRes;
        this.superSample = superSample;
        this.engine = engine;
        this.sampling = sampling;
    }

    /** The adaptive threshold the command line and the benchmark use: 2 of 255 levels. */
    public static final float ADAPTIVE_THRESHOLD = 2 / 255f;
    /** The seed of the jitter and Sobol samplers when none is given. */
    public static final long DEFAULT_SEED = 1;
    /** The fewest samples an error-driven pixel takes when the command line does not say. */
    public static final int ERROR_MIN_SAMPLES = 8;
    /** Samples an error-driven pixel takes between two looks at its error. */
    public static final int ERROR_BATCH = 4;

    /**
     * A renderer that first takes only the four corner samples of each pixel's grid and takes the
     * others only where those differ: by more than threshold in some channel (on the 0–1 scale).
     * Flat regions then cost 4 samples instead of s²; only grids of 3 × 3 and more can save any.
     * Only for the course's grid.
     */
    public Renderer adaptive(final float threshold) {
        if (!(threshold >= 0))
            throw new IllegalArgumentException("the adaptive threshold " + threshold + " is not a non-negative number");
        return with(new Sampling(sampling.pattern, sampling.seed, threshold, sampling.maxError, sampling.minSamples));
    }

    /**
     * A renderer whose samples go where pattern puts them; seed chooses the jitter and Sobol
     * positions (the course's grid has none). Supersample s still means s × s samples per pixel.
     */
    public Renderer sampler(final SamplePattern pattern, final long seed) {
        if (pattern == null)
            throw new IllegalArgumentException("the sample pattern is null");
        return with(new Sampling(pattern, seed, sampling.cornerThreshold, sampling.maxError, sampling.minSamples));
    }

    /**
     * A renderer that takes each pixel's samples in batches of {@link #ERROR_BATCH}, after at least
     * minSamples, until the estimated standard error of the pixel's mean is below maxLevels (on
     * the 0–255 scale, in every channel) or all s² are taken; 0 takes them all. The estimate is the samples' standard
     * deviation over √n; minSamples guards against features so thin that the first few samples all
     * miss them. The course's grid is then visited in an order that spreads its prefixes.
     */
    public Renderer errorAdaptive(final float maxLevels, final int minSamples) {
        if (!(maxLevels >= 0 && maxLevels <= 255))
            throw new IllegalArgumentException("the error threshold " + maxLevels + " is not between 0 and 255 levels");
        if (minSamples < 2)
            throw new IllegalArgumentException("the minimum sample count " + minSamples
                    + " is below 2 (an error needs two samples to be estimated)");
        return with(new Sampling(sampling.pattern, sampling.seed, sampling.cornerThreshold, maxLevels, minSamples));
    }

    private Renderer with(final Sampling changed) {
        return new Renderer(scene, xRes, yRes, superSample, engine, changed);
    }

    /** Nearest-hit rays traced so far by this renderer's threads (camera rays, and any shaders spawn). */
    public long primaryRays() {
        synchronized (made) {
            return made.stream().mapToLong(Sampler::primaryRays).sum();
        }
    }

    /** Shadow rays traced so far by this renderer's threads. */
    public long shadowRays() {
        synchronized (made) {
            return made.stream().mapToLong(Sampler::shadowRays).sum();
        }
    }

    /** The engine's box and triangle tests so far, by this renderer's threads (see {@link SearchTests}). */
    public SearchTests searchTests() {
        synchronized (made) {
            return made.stream().map(Sampler::searchTests).reduce(SearchTests.NONE, SearchTests::plus);
        }
    }

    /** This thread's sampler; the scene is compiled by the first thread that asks. */
    private Sampler newSampler() {
        Supplier<Sampler> s = samplers;
        if (s == null) {
            synchronized (this) {
                if (samplers == null)
                    samplers = engine == Engine.COMPILED ? Sampler.compiled(scene) : Sampler.course(scene);
                s = samplers;
            }
        }
        final Sampler made = s.get();
        synchronized (this.made) {
            this.made.add(made);
        }
        return made;
    }

    /** The pixels of the rectangle at (x, y) of size w × h, row-major, as 0xRRGGBB. */
    public class Work {
        public final int[] pixels;
        public final int x, y, w, h;

        public Work(final int x, final int y, final int w, final int h) {
            this.x = x;
            this.y = y;
            this.w = w;
            this.h = h;
            this.pixels = new int[w * h];
        }
    }

    /** A task that renders the rectangle at (sx, sy) of size w × h. */
    public Callable<Work> render(final int sx, final int sy, final int w, final int h) {
        requireSize(w, h);
        return () -> {
            final Work work = new Work(sx, sy, w, h);
            final float[] rgb = linear(sx, sy, w, h);
            for (int i = 0; i < work.pixels.length; i++)
                work.pixels[i] = Color.rgb(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
            return work;
        };
    }

    /**
     * A task that renders the rectangle at (sx, sy) of size w × h as linear colours: three floats
     * (red, green, blue in [0, 1]) per pixel, row-major, the running means before they are cut to
     * 8 bits.
     */
    public Callable<float[]> renderLinear(final int sx, final int sy, final int w, final int h) {
        requireSize(w, h);
        return () -> linear(sx, sy, w, h);
    }

    private static void requireSize(final int w, final int h) {
        if (w < 0 || h < 0)
            throw new IllegalArgumentException("the work size " + w + "x" + h + " is negative");
    }

    private float[] linear(final int sx, final int sy, final int w, final int h) {
        final float[] rgb = new float[3 * w * h];
        final Sampler s = sampler.get();
        final float[] samples = new float[3 * 5];
        final SamplePositions positions = new SamplePositions(sampling.pattern, sampling.seed, xRes, yRes, superSample,
                sx, sy, sampling.maxError >= 0);
        for (int y = 0; y < h; y++, positions.nextRow())
            for (int x = 0; x < w; x++, positions.nextPixel()) {
                final int at = 3 * (y * w + x);
                if (sampling.maxError >= 0)
                    errorDriven(s, positions, samples, rgb, at);
                else if (sampling.cornerThreshold >= 0 && superSample >= 3)
                    cornerRule(s, positions, samples, rgb, at);
                else
                    all(s, positions, samples, rgb, at);
            }
        return rgb;
    }

    /** Where the four corner samples go in the scratch array, then the current sample. */
    private static final int CORNERS = 0, CURRENT = 12;

    /** The running mean of all the pixel's samples, into out[at .. at+2]. */
    private static void all(final Sampler sampler, final SamplePositions positions, final float[] samples,
            final float[] out, final int at) {
        out[at] = out[at + 1] = out[at + 2] = 0;
        for (int k = 0; k < positions.count(); k++) {
            sampler.sample(positions.x(k), positions.y(k), samples, CURRENT);
            accumulate(out, at, k, samples, CURRENT);
        }
    }

    /** The corner rule of {@link #adaptive(float)}, on the course's grid (row by row). */
    private void cornerRule(final Sampler sampler, final SamplePositions positions, final float[] samples,
            final float[] out, final int at) {
        final int s = superSample, last = s * s - 1;
        for (int c = 0; c < 4; c++)
            sampler.sample(positions.x(corner(c, s)), positions.y(corner(c, s)), samples, CORNERS + 3 * c);
        if (cornerSpread(samples) <= sampling.cornerThreshold) {
            mean(samples, CORNERS, 4, out, at);
            return;
        }
        out[at] = out[at + 1] = out[at + 2] = 0;
        for (int k = 0, c = 0; k <= last; k++) {
            if (c < 4 && k == corner(c, s)) {
                accumulate(out, at, k, samples, CORNERS + 3 * c++);
            } else {
                sampler.sample(positions.x(k), positions.y(k), samples, CURRENT);
                accumulate(out, at, k, samples, CURRENT);
            }
        }
    }

    /** The sample number of corner c of an s × s grid, row by row: top left, top right, bottom left, bottom right. */
    private static int corner(final int c, final int s) {
        return (c >> 1) * s * (s - 1) + (c & 1) * (s - 1);
    }

    /**
     * The samples of {@link #errorAdaptive(float, int)}: the running mean as {@link #all} takes it,
     * and beside it the channels' variances (Welford's update, in double), looked at after the
     * minimum count and after each batch.
     */
    private void errorDriven(final Sampler sampler, final SamplePositions positions, final float[] samples,
            final float[] out, final int at) {
        out[at] = out[at + 1] = out[at + 2] = 0;
        final int total = positions.count();
        final double maxVariance = square(sampling.maxError / 255.0);
        double mr = 0, mg = 0, mb = 0, sr = 0, sg = 0, sb = 0;
        int n = 0;
        for (int next = Math.min(sampling.minSamples, total);; next = Math.min(total, n + ERROR_BATCH)) {
            for (; n < next; n++) {
                sampler.sample(positions.x(n), positions.y(n), samples, CURRENT);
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
