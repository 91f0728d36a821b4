package raytracer.render;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletionService;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorCompletionService;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import raytracer.core.Renderer;

/**
 * Renders a whole image with a {@link Renderer} on several threads, one square tile per task. The
 * first failing tile aborts the render: the other tasks are cancelled and its cause is thrown.
 */
public final class TileRenderer {

    public static final int TILE = 16;

    private TileRenderer() {
    }

    /**
     * @return the image's pixels, row-major, as 0xRRGGBB
     * @throws RenderException if a tile fails or the render is interrupted
     */
    public static int[] render(final Renderer renderer, final int width, final int height, final int threads) {
        if (threads <= 0)
            throw new IllegalArgumentException("the thread count " + threads + " is not positive");
        final int[] image = new int[Math.multiplyExact(width, height)];
        final ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            final Thread t = new Thread(r, "render");
            t.setDaemon(true);
            return t;
        });
        try {
            final CompletionService<Renderer.Work> done = new ExecutorCompletionService<>(pool);
            final List<Future<Renderer.Work>> tasks = new ArrayList<>();
            for (int y = 0; y < height; y += TILE)
                for (int x = 0; x < width; x += TILE)
                    tasks.add(done.submit(renderer.render(x, y, Math.min(TILE, width - x), Math.min(TILE, height - y))));
            for (int i = 0; i < tasks.size(); i++)
                copy(done.take().get(), image, width);
            return image;
        } catch (final ExecutionException e) {
            throw new RenderException("rendering failed: " + e.getCause(), e.getCause());
        } catch (final InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new RenderException("rendering was interrupted", e);
        } finally {
            pool.shutdownNow();
        }
    }

    private static void copy(final Renderer.Work work, final int[] image, final int width) {
        for (int row = 0; row < work.h; row++)
            System.arraycopy(work.pixels, row * work.w, image, (work.y + row) * width + work.x, work.w);
    }
}
