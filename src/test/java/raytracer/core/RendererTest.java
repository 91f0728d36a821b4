package raytracer.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.render.TileRenderer;
import raytracer.sampling.SamplePattern;
import raytracer.scene.CourseScene;

@Tag("project")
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

    @Test
    void sampler_everySeededPattern_sameImageForAnyThreadCountAndWorkUnit() throws Exception {
        // Not the course's grid: its positions are summed from each work unit's corner, as the course's are.
        final Scene scene = CourseScene.build((String) null, 48, 32, Vec3.ZERO, CourseScene.ModelForm.MESH).scene();
        for (final SamplePattern pattern : SamplePattern.seeded()) {
            final Renderer renderer = new Renderer(scene, 48, 32, 3).sampler(pattern, 11);

            final int[] whole = renderer.render(0, 0, 48, 32).call().pixels;
            final int[] tiled = TileRenderer.render(renderer, 48, 32, 2);

            assertArrayEquals(whole, tiled, pattern.id());
        }
    }

    @Test
    void sampler_otherSeed_changesTheImage() throws Exception {
        final Scene scene = CourseScene.build((String) null, 48, 32, Vec3.ZERO, CourseScene.ModelForm.MESH).scene();

        final int[] one = new Renderer(scene, 48, 32, 2).sampler(SamplePattern.JITTER, 1).render(0, 0, 48, 32).call().pixels;
        final int[] two = new Renderer(scene, 48, 32, 2).sampler(SamplePattern.JITTER, 2).render(0, 0, 48, 32).call().pixels;

        assertFalse(Arrays.equals(one, two));
    }

    @Test
    void sampler_course_isTheDefault() throws Exception {
        final Scene scene = CourseScene.build((String) null, 48, 32, Vec3.ZERO, CourseScene.ModelForm.MESH).scene();

        assertArrayEquals(new Renderer(scene, 48, 32, 3).render(0, 0, 48, 32).call().pixels,
                new Renderer(scene, 48, 32, 3).sampler(SamplePattern.COURSE, 99).render(0, 0, 48, 32).call().pixels);
    }

    @Test
    void errorAdaptive_zeroThreshold_takesEverySample() throws Exception {
        final RecordingScene scene = new RecordingScene();

        new Renderer(scene, 10, 10, 4).sampler(SamplePattern.SOBOL, 3).errorAdaptive(0, 2).render(0, 0, 2, 1).call();

        assertEquals(2 * 16, scene.casts.size());
    }

    @Test
    void errorAdaptive_flatPixel_stopsAfterTheMinimum() throws Exception {
        final RecordingScene scene = new RecordingScene();

        new Renderer(scene, 10, 10, 8).sampler(SamplePattern.SOBOL, 1).errorAdaptive(1, 6).render(2, 3, 1, 1).call();

        assertEquals(6, scene.casts.size());
    }

    @Test
    void errorAdaptive_noisyPixel_takesEverySample() throws Exception {
        final RecordingScene scene = new RecordingScene() {
            private int n;

            @Override
            public Color getBackground() {
                return n++ % 2 == 0 ? Color.WHITE : Color.BLACK;
            }
        };

        new Renderer(scene, 10, 10, 5).sampler(SamplePattern.JITTER, 1).errorAdaptive(1, 4).render(0, 0, 1, 1).call();

        assertEquals(25, scene.casts.size());
    }

    @Test
    void errorAdaptive_stopsOnceTheErrorIsBelowTheThreshold() throws Exception {
        // Samples alternate between black and 20 levels of grey: after n samples the standard error of
        // the mean is about 10/√n levels, so a threshold of 2.5 levels is met at n = 16 (of 64).
        final Color grey = new Color(20 / 255f, 20 / 255f, 20 / 255f);
        final RecordingScene scene = new RecordingScene() {
            private int n;

            @Override
            public Color getBackground() {
                return n++ % 2 == 0 ? grey : Color.BLACK;
            }
        };

        new Renderer(scene, 10, 10, 8).sampler(SamplePattern.SOBOL, 1).errorAdaptive(2.6f, 4).render(0, 0, 1, 1).call();

        assertEquals(16, scene.casts.size());
    }

    @Test
    void adaptive_withAnotherSampler_throws() {
        final Renderer jitter = new Renderer(new RecordingScene(), 4, 4, 3).sampler(SamplePattern.JITTER, 1);

        assertThrows(IllegalArgumentException.class, () -> jitter.adaptive(0.01f));
        assertThrows(IllegalArgumentException.class,
                () -> new Renderer(new RecordingScene(), 4, 4, 3).adaptive(0.01f).sampler(SamplePattern.SOBOL, 1));
    }

    @Test
    void errorAdaptive_badArguments_throw() {
        final Renderer r = new Renderer(new RecordingScene(), 4, 4, 3);

        assertThrows(IllegalArgumentException.class, () -> r.errorAdaptive(-1, 4));
        assertThrows(IllegalArgumentException.class, () -> r.errorAdaptive(Float.NaN, 4));
        assertThrows(IllegalArgumentException.class, () -> r.errorAdaptive(256, 4));
        assertThrows(IllegalArgumentException.class, () -> r.errorAdaptive(1, 1));
        assertThrows(IllegalArgumentException.class, () -> r.adaptive(0.01f).errorAdaptive(1, 4));
        assertThrows(IllegalArgumentException.class, () -> r.sampler(null, 1));
    }

    @Test
    void errorAdaptive_courseGrid_spreadsItsFirstSamplesOverThePixel() throws Exception {
        final RecordingScene scene = new RecordingScene();
        final int s = 4, xRes = 10, yRes = 10;

        new Renderer(scene, xRes, yRes, s).errorAdaptive(1, 4).render(0, 0, 1, 1).call();

        // A flat pixel stops after the minimum: the four samples must lie in four different quadrants.
        assertEquals(4, scene.casts.size());
        final boolean[] quadrant = new boolean[4];
        for (final float[] c : scene.casts)
            quadrant[(c[0] * xRes + 0.5f >= 0.5f ? 1 : 0) + (c[1] * yRes + 0.5f >= 0.5f ? 2 : 0)] = true;
        assertArrayEquals(new boolean[] { true, true, true, true }, quadrant);
    }
}
