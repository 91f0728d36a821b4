package raytracer.core;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.function.Supplier;

import raytracer.compile.CompiledScene;
import raytracer.compile.Tracer;
import raytracer.compile.SearchTests;
import raytracer.math.Color;
import raytracer.pixels.PixelLoop;
import raytracer.pixels.Sampling;
import raytracer.pixels.StopRule;
import raytracer.sampling.SamplePattern;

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
 * as the course's colours are ({@link PixelLoop}). By default they lie on the course's grid;
 * {@link #sampling} (or {@link #sampler}, {@link #adaptive}, {@link #errorAdaptive}) chooses another
 * {@link SamplePattern} and a {@link StopRule} that takes fewer samples where a pixel does not need
 * them.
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
    private final PixelLoop pixels;
    private volatile Supplier<Tracer> tracers;
    private final ThreadLocal<Tracer> tracer = ThreadLocal.withInitial(this::newTracer);
    /** Every thread's tracer, for the ray counts. */
    private final List<Tracer> made = new ArrayList<>();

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
        if (sampling == null)
            throw new IllegalArgumentException("the sampling is null");
        this.scene = scene;
        this.xRes = xRes;
        this.yRes = yRes;
        this.superSample = superSample;
        this.engine = engine;
        this.sampling = sampling;
        this.pixels = new PixelLoop(sampling, xRes, yRes, superSample);
    }

    /** A renderer that samples as given: where the samples go and when a pixel stops. */
    public Renderer sampling(final Sampling changed) {
        return new Renderer(scene, xRes, yRes, superSample, engine, changed);
    }

    /** The corner rule ({@link StopRule.Corners}) with this threshold; only for the course's grid. */
    public Renderer adaptive(final float threshold) {
        if (sampling.stop() instanceof StopRule.ErrorBelow)
            throw new IllegalArgumentException("adaptive (the corner rule) and errorAdaptive exclude each other");
        return sampling(sampling.stop(new StopRule.Corners(threshold)));
    }

    /**
     * A renderer whose samples go where pattern puts them; seed chooses the jitter and Sobol
     * positions (the course's grid has none). Supersample s still means s × s samples per pixel.
     */
    public Renderer sampler(final SamplePattern pattern, final long seed) {
        return sampling(sampling.pattern(pattern, seed));
    }

    /**
     * Samples until the error of a pixel's mean is below maxLevels ({@link StopRule.ErrorBelow}); the
     * course's grid is then visited in an order that spreads its prefixes.
     */
    public Renderer errorAdaptive(final float maxLevels, final int minSamples) {
        if (sampling.stop() instanceof StopRule.Corners)
            throw new IllegalArgumentException("adaptive (the corner rule) and errorAdaptive exclude each other");
        return sampling(sampling.stop(new StopRule.ErrorBelow(maxLevels, minSamples)));
    }

    /** Nearest-hit rays traced so far by this renderer's threads (camera rays, and any shaders spawn). */
    public long primaryRays() {
        synchronized (made) {
            return made.stream().mapToLong(Tracer::primaryRays).sum();
        }
    }

    /** Shadow rays traced so far by this renderer's threads. */
    public long shadowRays() {
        synchronized (made) {
            return made.stream().mapToLong(Tracer::shadowRays).sum();
        }
    }

    /** The engine's box and triangle tests so far, by this renderer's threads (see {@link SearchTests}). */
    public SearchTests searchTests() {
        synchronized (made) {
            return made.stream().map(Tracer::searchTests).reduce(SearchTests.NONE, SearchTests::plus);
        }
    }

    /** This thread's tracer; the scene is compiled by the first thread that asks. */
    private Tracer newTracer() {
        Supplier<Tracer> s = tracers;
        if (s == null) {
            synchronized (this) {
                if (tracers == null)
                    tracers = engine == Engine.COMPILED ? Tracer.compiled(scene) : Tracer.course(scene);
                s = tracers;
            }
        }
        final Tracer made = s.get();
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
        return pixels.linear(tracer.get(), sx, sy, w, h);
    }
}
