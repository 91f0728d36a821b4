package raytracer.check.course;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import raytracer.core.Camera;
import raytracer.core.Scene;
import raytracer.core.Trace;
import raytracer.math.Color;

/**
 * The course's render loop, written out on the course's API alone: every sample is a
 * {@code Trace.primary(scene, camera.cast(x, y)).shade()}, so the picture and its time are the
 * implementation's own objects at work (the project's {@code Renderer} would hand known classes to
 * its own engine). Like the course, it works in 16-pixel units whose sample positions are summed in
 * float from the unit's corner, and averages a pixel's samples with {@code Color.avg(c, n)}.
 */
final class CourseRender {

    private static final int UNIT = 16;

    private CourseRender() {
    }

    /** The picture as 0xRRGGBB, row-major, with superSample² samples per pixel, on every core. */
    static int[] render(final Scene scene, final int width, final int height, final int superSample)
            throws Exception {
        final int threads = Math.max(1, Runtime.getRuntime().availableProcessors());
        final ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            final Thread t = new Thread(r, "check-render");
            t.setDaemon(true);
            return t;
        });
        final int[] rgb = new int[width * height];
        try {
            final List<Future<?>> units = new ArrayList<>();
            for (int y = 0; y < height; y += UNIT)
                for (int x = 0; x < width; x += UNIT) {
                    final int sx = x, sy = y;
                    units.add(pool.submit(() -> unit(scene, width, height, superSample, sx, sy, rgb)));
                }
            for (final Future<?> f : units)
                f.get();
        } finally {
            pool.shutdownNow();
        }
        return rgb;
    }

    private static void unit(final Scene scene, final int width, final int height, final int s, final int sx,
            final int sy, final int[] rgb) {
        final Camera camera = scene.getCamera();
        final float dx = 1.0f / width, dy = 1.0f / height, sdx = dx / s, sdy = dy / s;
        final float startX = sx * dx;
        float by = sy * dy;
        for (int y = sy; y < Math.min(sy + UNIT, height); y++, by += dy) {
            float bx = startX;
            for (int x = sx; x < Math.min(sx + UNIT, width); x++, bx += dx) {
                Color mean = Color.BLACK;
                int n = 0;
                float py = by - s / 2.0f * sdy;
                for (int j = 0; j < s; j++, py += sdy) {
                    float px = bx - s / 2.0f * sdx;
                    for (int i = 0; i < s; i++, px += sdx)
                        mean = mean.avg(Trace.primary(scene, camera.cast(px, py)).shade(), n++);
                }
                rgb[y * width + x] = mean.rgb();
            }
        }
    }
}
