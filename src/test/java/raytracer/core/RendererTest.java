package raytracer.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.List;

import org.junit.jupiter.api.Test;

import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.scene.CourseScene;

class RendererTest {

    /** A scene that hits nothing and records where its camera was asked to cast. */
    private static class RecordingScene implements Scene {
        final List<float[]> casts = new ArrayList<>();
        Color background = Color.BLACK;

        @Override
        public Color getBackground() {
            return background;
        }

        @Override
        public Camera getCamera() {
            return (x, y) -> {
                casts.add(new float[] { x, y });
                return new Ray(Point.ORIGIN, Vec3.Z);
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
    }

    @Test
    void render_workWithinAWorkUnit_hasThatUnitsPixels() throws Exception {
        final Scene scene = CourseScene.build((String) null, 64, 48, Vec3.ZERO, CourseScene.ModelForm.MESH).scene();
        final Renderer renderer = new Renderer(scene, 64, 48, 2);

        final Renderer.Work part = renderer.render(16, 32, 8, 4).call();
        final Renderer.Work unit = renderer.render(16, 32, 16, 16).call();

        // Samples are placed from the rectangle's corner: the part is the unit's top-left 8 × 4 pixels.
        for (int y = 0; y < 4; y++)
            for (int x = 0; x < 8; x++)
                assertEquals(unit.pixels[y * 16 + x], part.pixels[y * 8 + x], "pixel " + x + ", " + y);
        assertTrue(Arrays.stream(part.pixels).distinct().count() > 1, "the test needs a rectangle with content");
    }

    @Test
    void render_background_fillsEveryPixel() throws Exception {
        final RecordingScene scene = new RecordingScene();
        scene.background = Color.RED;

        final int[] pixels = new Renderer(scene, 10, 10, 2).render(0, 0, 3, 2).call().pixels;

        for (final int p : pixels)
            assertEquals(0xFF0000, p);
    }

    @Test
    void render_superSample_castsTheCourseGrid() throws Exception {
        final RecordingScene scene = new RecordingScene();
        final int s = 3, xRes = 40, yRes = 20, px = 5, py = 7;

        new Renderer(scene, xRes, yRes, s).render(px, py, 1, 1).call();

        assertEquals(s * s, scene.casts.size());
        int k = 0;
        for (int j = 0; j < s; j++)
            for (int i = 0; i < s; i++) {
                final float[] c = scene.casts.get(k++);
                assertEquals((px + (i - s / 2f) / s) / xRes, c[0], 1e-6, "x of sample " + i + "," + j);
                assertEquals((py + (j - s / 2f) / s) / yRes, c[1], 1e-6, "y of sample " + i + "," + j);
            }
    }

    @Test
    void render_samples_averagedByRunningMean() throws Exception {
        final Scene alternating = new RecordingScene() {
            private int n;

            @Override
            public Color getBackground() {
                return n++ % 2 == 0 ? Color.WHITE : Color.BLACK;
            }
        };

        final int[] pixels = new Renderer(alternating, 4, 4, 2).render(0, 0, 1, 1).call().pixels;

        assertEquals(0x7F7F7F, pixels[0]);
    }

    @Test
    void adaptive_uniformPixel_takesOnlyTheFourCornerSamples() throws Exception {
        final RecordingScene scene = new RecordingScene();

        new Renderer(scene, 10, 10, 4).adaptive(0.01f).render(2, 3, 1, 1).call();

        assertEquals(4, scene.casts.size());
    }

    @Test
    void adaptive_differingCorners_takesEverySampleOnce() throws Exception {
        final RecordingScene scene = new RecordingScene() {
            private int n;

            @Override
            public Color getBackground() {
                return n++ == 1 ? Color.WHITE : Color.BLACK;
            }
        };

        final int[] pixels = new Renderer(scene, 10, 10, 4).adaptive(0.01f).render(0, 0, 1, 1).call().pixels;

        assertEquals(16, scene.casts.size());
        assertEquals(0x0F0F0F, pixels[0]);
    }

    @Test
    void adaptive_badThreshold_throws() {
        assertThrows(IllegalArgumentException.class, () -> new Renderer(new RecordingScene(), 4, 4, 3).adaptive(-1));
        assertThrows(IllegalArgumentException.class,
                () -> new Renderer(new RecordingScene(), 4, 4, 3).adaptive(Float.NaN));
    }

    @Test
    void constructor_badResolution_throws() {
        assertThrows(IllegalArgumentException.class, () -> new Renderer(new RecordingScene(), 0, 10, 1));
        assertThrows(IllegalArgumentException.class, () -> new Renderer(new RecordingScene(), 10, 10, 0));
    }
}
