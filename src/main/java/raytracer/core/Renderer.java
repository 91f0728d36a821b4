package raytracer.core;

import java.util.concurrent.Callable;

import raytracer.math.Color;

/**
 * Renders a scene into pixels, a rectangle (a {@link Work} unit) at a time so that rectangles can be
 * rendered in parallel.
 *
 * <p>Each pixel averages superSample² primary rays on the course's grid ({@link SampleGrid}) with
 * the running mean {@code avg(c, n)}.
 */
public class Renderer {

    private final Scene scene;
    private final Camera camera;
    private final int xRes, yRes, superSample;

    public Renderer(final Scene scene, final int xRes, final int yRes, final int superSample) {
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
            final SampleGrid grid = new SampleGrid(xRes, yRes, superSample, sx, sy);
            for (int y = 0; y < h; y++, grid.nextRow())
                for (int x = 0; x < w; x++, grid.nextPixel())
                    work.pixels[y * w + x] = pixel(grid).rgb();
            return work;
        };
    }

    /** The running mean of the pixel's samples. */
    private Color pixel(final SampleGrid grid) {
        Color mean = Color.BLACK;
        int n = 0;
        for (int j = 0; j < superSample; j++)
            for (int i = 0; i < superSample; i++)
                mean = mean.avg(Trace.primary(scene, camera.cast(grid.x(i), grid.y(j))).shade(), n++);
        return mean;
    }
}
