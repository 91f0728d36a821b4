package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Collection;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Camera;
import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.scene.CourseScene;

@Tag("project")
class TileRendererTest {

    /** A scene that hits nothing; its camera fails near the bottom-right corner if asked to. */
    private static Scene empty(final boolean fail) {
        return new Scene() {
            @Override
            public Color getBackground() {
                return Color.BLACK;
            }

            @Override
            public Camera getCamera() {
                return (x, y) -> {
                    if (fail && x > 0.9f && y > 0.9f)
                        throw new IllegalStateException("broken camera");
                    return new Ray(new Point(x, y, 0), Vec3.Z);
                };
            }

            @Override
            public Collection<LightSource> getLightSources() {
                return List.of();
            }

            @Override
            public Hit hit(final Ray ray) {
                return Hit.No.get();
            }
        };
    }

    /** The course's 16-pixel work units rendered one after the other and placed by hand. */
    private static int[] tileByTile(final Renderer renderer, final int w, final int h) throws Exception {
        final int[] image = new int[w * h];
        for (int y = 0; y < h; y += TileRenderer.TILE)
            for (int x = 0; x < w; x += TileRenderer.TILE) {
                final Renderer.Work work = renderer.render(x, y, Math.min(TileRenderer.TILE, w - x),
                        Math.min(TileRenderer.TILE, h - y)).call();
                for (int row = 0; row < work.h; row++)
                    System.arraycopy(work.pixels, row * work.w, image, (y + row) * w + x, work.w);
            }
        return image;
    }

    @Test
    void render_anyThreadCountAndSize_everyPixelAsTheWorkUnitsRenderThem() throws Exception {
        for (final int[] size : new int[][] { { 37, 21 }, { 16, 16 }, { 48, 17 }, { 5, 3 } }) {
            final int w = size[0], h = size[1];
            final Scene scene = CourseScene.build((String) null, w, h, Vec3.ZERO, CourseScene.ModelForm.MESH).scene();
            final int[] expected = tileByTile(new Renderer(scene, w, h, 2), w, h);
            for (final int threads : new int[] { 1, 2, 3, 7 })
                assertArrayEquals(expected, TileRenderer.render(new Renderer(scene, w, h, 2), w, h, threads),
                        w + "x" + h + " on " + threads + " threads");
        }
    }

    @Test
    void render_failingTile_abortsWithTheCause() {
        final RenderException e = assertThrows(RenderException.class,
                () -> TileRenderer.render(new Renderer(empty(true), 64, 64, 1), 64, 64, 2));

        assertTrue(e.getCause() instanceof IllegalStateException);
        assertTrue(e.getMessage().contains("broken camera"), e.getMessage());
    }
    @Test
    void spreadingStride_anyTileCount_takesEveryTileOnce() {
        for (int total = 1; total <= 3000; total++) {
            final int stride = TileRenderer.spreadingStride(total);
            final boolean[] taken = new boolean[total];
            for (int n = 0; n < total; n++) {
                final int t = (int) ((long) n * stride % total);
                assertFalse(taken[t], () -> "tile taken twice of " + stride);
                taken[t] = true;
            }
        }
    }

    @Test
    void spreadingStride_firstTiles_lieAllOverTheImage() {
        // 1920x1080: 120 x 68 tiles. The first 16 should meet every quarter of the rows and columns.
        final int columns = 120, total = columns * 68, stride = TileRenderer.spreadingStride(total);
        final boolean[] rowQuarter = new boolean[4], columnQuarter = new boolean[4];
        for (int n = 0; n < 16; n++) {
            final int t = (int) ((long) n * stride % total);
            rowQuarter[t / columns * 4 / 68] = true;
            columnQuarter[t % columns * 4 / columns] = true;
        }
        assertArrayEquals(new boolean[] { true, true, true, true }, rowQuarter);
        assertArrayEquals(new boolean[] { true, true, true, true }, columnQuarter);
    }
}
