package raytracer.core;

import java.util.concurrent.Callable;

import raytracer.engine.CompiledScene;
import raytracer.math.Color;

/**
 * Renders a scene into pixels, a rectangle (a {@link Work} unit) at a time so that rectangles can be
 * rendered in parallel.
 *
 * <p>By default the scene is compiled once, at the first render ({@link Engine#COMPILED}); shaders
 * see the same hits as through the scene itself. {@link Engine#COURSE} renders through the scene's
 * own {@code hit}, as the course did. A scene must not change while a renderer uses it.
 *
 * <p>Each pixel averages superSample² primary rays on the course's grid ({@link SampleGrid}) with
 * the running mean {@code avg(c, n)}.
 */
public class Renderer {

    /** How rays find what they hit. */
    public enum Engine {
        /** Through the scene's own {@code hit}, object by object, as the course's renderer does. */
        COURSE,
        /** Through the scene compiled into flat arrays ({@link CompiledScene}), where possible. */
        COMPILED
    }

    private final Scene scene;
    private final Camera camera;
    private final int xRes, yRes, superSample;
    private final Engine engine;
    /** Below this spread of the corner samples a pixel takes no more samples; negative: always all. */
    private final float adaptiveThreshold;
    private volatile Scene target;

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
        this.scene = scene;
        this.camera = scene.getCamera();
        this.xRes = xRes;
        this.yRes = yRes;
        this.superSample = superSample;
        this.engine = engine;
        this.adaptiveThreshold = adaptiveThreshold;
    }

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

    /** The scene rays are traced in: compiled on first use, unless the course engine was asked for. */
    private Scene target() {
        Scene t = target;
        if (t == null) {
            synchronized (this) {
                if (target == null)
                    target = engine == Engine.COMPILED ? CompiledScene.compile(scene) : scene;
                t = target;
            }
        }
        return t;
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
        if (w < 0 || h < 0)
            throw new IllegalArgumentException("the work size " + w + "x" + h + " is negative");
        return () -> {
            final Work work = new Work(sx, sy, w, h);
            final Scene traced = target();
            final SampleGrid grid = new SampleGrid(xRes, yRes, superSample, sx, sy);
            for (int y = 0; y < h; y++, grid.nextRow())
                for (int x = 0; x < w; x++, grid.nextPixel())
                    work.pixels[y * w + x] = pixel(traced, grid).rgb();
            return work;
        };
    }

    /**
     * A task that renders the rectangle at (sx, sy) of size w × h as linear colours: three floats
     * (red, green, blue in [0, 1]) per pixel, row-major, the running means before they are cut to
     * 8 bits.
     */
    public Callable<float[]> renderLinear(final int sx, final int sy, final int w, final int h) {
        if (w < 0 || h < 0)
            throw new IllegalArgumentException("the work size " + w + "x" + h + " is negative");
        return () -> {
            final float[] rgb = new float[3 * w * h];
            final Scene traced = target();
            final SampleGrid grid = new SampleGrid(xRes, yRes, superSample, sx, sy);
            for (int y = 0; y < h; y++, grid.nextRow())
                for (int x = 0; x < w; x++, grid.nextPixel()) {
                    final Color c = pixel(traced, grid);
                    final int k = 3 * (y * w + x);
                    rgb[k] = c.x();
                    rgb[k + 1] = c.y();
                    rgb[k + 2] = c.z();
                }
            return rgb;
        };
    }

    /** The running mean of the pixel's samples. */
    private Color pixel(final Scene traced, final SampleGrid grid) {
        final int s = superSample;
        Color[] corners = null;
        if (adaptiveThreshold >= 0 && s >= 3) {
            corners = new Color[] { sample(traced, grid, 0, 0), sample(traced, grid, s - 1, 0),
                    sample(traced, grid, 0, s - 1), sample(traced, grid, s - 1, s - 1) };
            if (spread(corners) <= adaptiveThreshold) {
                Color mean = Color.BLACK;
                for (int n = 0; n < 4; n++)
                    mean = mean.avg(corners[n], n);
                return mean;
            }
        }
        Color mean = Color.BLACK;
        int n = 0;
        for (int j = 0; j < s; j++)
            for (int i = 0; i < s; i++)
                mean = mean.avg(corners != null && (i == 0 || i == s - 1) && (j == 0 || j == s - 1)
                        ? corners[(i == 0 ? 0 : 1) + (j == 0 ? 0 : 2)]
                        : sample(traced, grid, i, j), n++);
        return mean;
    }

    private Color sample(final Scene traced, final SampleGrid grid, final int i, final int j) {
        return Trace.primary(traced, camera.cast(grid.x(i), grid.y(j))).shade();
    }

    /** The largest difference between two of the colours in one channel. */
    private static float spread(final Color[] colours) {
        float spread = 0;
        for (int c = 0; c < 3; c++) {
            float lo = 1, hi = 0;
            for (final Color colour : colours) {
                lo = Math.min(lo, colour.get(c));
                hi = Math.max(hi, colour.get(c));
            }
            spread = Math.max(spread, hi - lo);
        }
        return spread;
    }
}
