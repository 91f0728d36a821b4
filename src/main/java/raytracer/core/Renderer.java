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
    private volatile Scene target;

    public Renderer(final Scene scene, final int xRes, final int yRes, final int superSample) {
        this(scene, xRes, yRes, superSample, Engine.COMPILED);
    }

    public Renderer(final Scene scene, final int xRes, final int yRes, final int superSample, final Engine engine) {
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

    /** The running mean of the pixel's samples. */
    private Color pixel(final Scene traced, final SampleGrid grid) {
        Color mean = Color.BLACK;
        int n = 0;
        for (int j = 0; j < superSample; j++)
            for (int i = 0; i < superSample; i++)
                mean = mean.avg(Trace.primary(traced, camera.cast(grid.x(i), grid.y(j))).shade(), n++);
        return mean;
    }
}
