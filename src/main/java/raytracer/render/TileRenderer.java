package raytracer.render;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;

import raytracer.core.Renderer;
import raytracer.provenance.Blame;

/**
 * Renders a whole image with a {@link Renderer} on several threads. The image is cut into the
 * course's 16-pixel work units; each thread takes the next unrendered one until none is left, so
 * threads that finish cheap tiles early take over the rest. They come in an order spread over the
 * image ({@link #spreadingStride}); a tile's pixels do not depend on when it is rendered. The first
 * failing tile stops all threads and its cause is thrown.
 */
public final class TileRenderer {

    public static final int TILE = 16;

    /** Told how many tiles of how many are done, from the render threads. */
    public interface Progress {
        void tilesDone(int done, int total);
    }

    private TileRenderer() {
    }

    /**
     * @return the image's pixels, row-major, as 0xRRGGBB
     * @throws RenderException if a tile fails or the render is interrupted
     */
    public static int[] render(final Renderer renderer, final int width, final int height, final int threads) {
        return render(renderer, width, height, threads, (done, total) -> {
        });
    }

    public static int[] render(final Renderer renderer, final int width, final int height, final int threads,
            final Progress progress) {
        final int[] image = new int[Math.multiplyExact(width, height)];
        forEachTile(width, height, threads, progress, (x, y, w, h) -> {
            final Renderer.Work work = renderer.render(x, y, w, h).call();
            for (int row = 0; row < h; row++)
                System.arraycopy(work.pixels, row * w, image, (y + row) * width + x, w);
        });
        return image;
    }

    /** The image as linear colours, three floats per pixel (see {@link Renderer#renderLinear}). */
    public static float[] renderLinear(final Renderer renderer, final int width, final int height, final int threads,
            final Progress progress) {
        final float[] image = new float[Math.multiplyExact(3, Math.multiplyExact(width, height))];
        forEachTile(width, height, threads, progress, (x, y, w, h) -> {
            final float[] rgb = renderer.renderLinear(x, y, w, h).call();
            for (int row = 0; row < h; row++)
                System.arraycopy(rgb, 3 * row * w, image, 3 * ((y + row) * width + x), 3 * w);
        });
        return image;
    }

    /**
     * The step through the tiles, coprime to their count so that every tile comes once: about the
     * golden section of the count, so that the first tiles lie all over the image. The JIT compiles
     * the tracer for what its first samples meet; in rows from the top, that is the sky, and code
     * compiled for the sky alone is thrown away and compiled again at the first hit of each kind
     * (docs/engine.md counts the compiles both ways).
     */
    static int spreadingStride(final int total) {
        int stride = Math.max(1, (int) Math.round(total * 0.6180339887498949));
        while (gcd(stride, total) != 1)
            stride++;
        return stride;
    }

    private static int gcd(final int a, final int b) {
        return b == 0 ? a : gcd(b, a % b);
    }

    private interface Tile {
        void render(int x, int y, int w, int h) throws Exception;
    }

    private static void forEachTile(final int width, final int height, final int threads, final Progress progress,
            final Tile tile) {
        if (threads <= 0)
            throw new IllegalArgumentException("the thread count " + threads + " is not positive");
        final int columns = (width + TILE - 1) / TILE, total = columns * ((height + TILE - 1) / TILE);
        final int stride = spreadingStride(total);
        final AtomicInteger next = new AtomicInteger(), done = new AtomicInteger();
        final AtomicReference<Throwable> failure = new AtomicReference<>();
        final Runnable worker = () -> {
            for (int n = next.getAndIncrement(); n < total && failure.get() == null; n = next.getAndIncrement()) {
                final int t = (int) ((long) n * stride % total);
                final int x = t % columns * TILE, y = t / columns * TILE;
                try {
                    tile.render(x, y, Math.min(TILE, width - x), Math.min(TILE, height - y));
                } catch (final Throwable e) {
                    failure.compareAndSet(null, e);
                    return;
                }
                progress.tilesDone(done.incrementAndGet(), total);
            }
        };
        final List<Thread> pool = new ArrayList<>();
        for (int i = 0; i < threads; i++) {
            final Thread t = new Thread(worker, "render-" + i);
            t.setDaemon(true);
            t.start();
            pool.add(t);
        }
        try {
            for (final Thread t : pool)
                t.join();
        } catch (final InterruptedException e) {
            failure.compareAndSet(null, e);
            Thread.currentThread().interrupt();
            for (final Thread t : pool)
                t.interrupt();
            throw new RenderException("rendering was interrupted", e);
        }
        final Throwable cause = failure.get();
        if (cause != null)
            throw new RenderException("rendering failed: " + Blame.describe(cause), cause);
    }
}
