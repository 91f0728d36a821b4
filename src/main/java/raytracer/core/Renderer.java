package raytracer.core;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.function.Supplier;

import raytracer.compile.CompiledScene;
import raytracer.compile.Sampler;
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
 * <p>Each pixel averages superSample² primary rays on the course's grid ({@link SampleGrid}) with
 * the running mean {@code avg(c, n)}, clamped as the course's colours are.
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
    /** Below this spread of the corner samples a pixel takes no more samples; negative: always all. */
    private final float adaptiveThreshold;
    private volatile Supplier<Sampler> samplers;
    private final ThreadLocal<Sampler> sampler = ThreadLocal.withInitial(this::newSampler);
    /** Every thread's sampler, for the ray counts. */
    private final List<Sampler> made = new ArrayList<>();

    public Renderer(final Scene scene, final int xRes, final int yRes, final int superSample) {
        this(scene, xRes, yRes, superSample, Engine.COMPILED);
    }

    public Renderer(final Scene scene, final int xRes, final int yRes, final int superSample, final Engine engine) {
        this(scene, xRes, yRes, superSample, engine, -1);
    }

    private Renderer(final Scene scene, final int xRes, final int yRes, final int superSample, final Engine engine,
            final float adaptiveThreshold) {
        if (scene == null)
            throw new IllegalArgumentException("the scene is null");
        if (xRes <= 0 || yRes <= 0)
            throw new IllegalArgumentException("the resolution " + xRes + "x" + yRes + " is not positive");
        if (superSample <= 0)
            throw new IllegalArgumentException("the supersampling " + superSample + " is not positive");
        if (engine == null)
            throw new IllegalArgumentException("the engine is null");
        this.scene = scene;
        this.xRes = xRes;
        this.yRes = yRes;
        this.superSample = superSample;
        this.engine = engine;
        this.adaptiveThreshold = adaptiveThreshold;
    }

    /** The adaptive threshold the command line and the benchmark use: 2 of 255 levels. */
    public static final float ADAPTIVE_THRESHOLD = 2 / 255f;

    /**
     * A renderer that first takes only the four corner samples of each pixel's grid and takes the
     * others only where those differ: by more than threshold in some channel (on the 0–1 scale).
     * Flat regions then cost 4 samples instead of s²; only grids of 3 × 3 and more can save any.
     */
    public Renderer adaptive(final float threshold) {
        if (!(threshold >= 0))
            throw new IllegalArgumentException("the adaptive threshold " + threshold + " is not a non-negative number");
        return new Renderer(scene, xRes, yRes, superSample, engine, threshold);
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
        final SampleGrid grid = new SampleGrid(xRes, yRes, superSample, sx, sy);
        for (int y = 0; y < h; y++, grid.nextRow())
            for (int x = 0; x < w; x++, grid.nextPixel())
                pixel(s, grid, samples, rgb, 3 * (y * w + x));
        return rgb;
    }

    /** Where the four corner samples go in the scratch array, then the current sample. */
    private static final int CORNERS = 0, CURRENT = 12;

    /** The running mean of the pixel's samples, into out[at .. at+2]. */
    private void pixel(final Sampler sampler, final SampleGrid grid, final float[] samples, final float[] out,
            final int at) {
        final int s = superSample;
        boolean corners = false;
        if (adaptiveThreshold >= 0 && s >= 3) {
            sampler.sample(grid.x(0), grid.y(0), samples, CORNERS);
            sampler.sample(grid.x(s - 1), grid.y(0), samples, CORNERS + 3);
            sampler.sample(grid.x(0), grid.y(s - 1), samples, CORNERS + 6);
            sampler.sample(grid.x(s - 1), grid.y(s - 1), samples, CORNERS + 9);
            if (cornerSpread(samples) <= adaptiveThreshold) {
                mean(samples, CORNERS, 4, out, at);
                return;
            }
            corners = true;
        }
        out[at] = out[at + 1] = out[at + 2] = 0;
        int n = 0;
        for (int j = 0; j < s; j++)
            for (int i = 0; i < s; i++) {
                if (corners && (i == 0 || i == s - 1) && (j == 0 || j == s - 1)) {
                    accumulate(out, at, n++, samples, CORNERS + 3 * ((i == 0 ? 0 : 1) + (j == 0 ? 0 : 2)));
                } else {
                    sampler.sample(grid.x(i), grid.y(j), samples, CURRENT);
                    accumulate(out, at, n++, samples, CURRENT);
                }
            }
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
