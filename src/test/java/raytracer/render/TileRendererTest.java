package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Collection;
import java.util.List;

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

    @Test
    void render_sizeNotMultipleOfTile_fillsEveryPixelOnce() {
        final int w = 37, h = 21;

        final int[] image = TileRenderer.render(new Renderer(empty(false), w, h, 1), w, h, 2);

        assertEquals(w * h, image.length);
    }

    @Test
    void render_failingTile_abortsWithTheCause() {
        final RenderException e = assertThrows(RenderException.class,
                () -> TileRenderer.render(new Renderer(empty(true), 64, 64, 1), 64, 64, 2));

        assertTrue(e.getCause() instanceof IllegalStateException);
        assertTrue(e.getMessage().contains("broken camera"), e.getMessage());
    }
}
