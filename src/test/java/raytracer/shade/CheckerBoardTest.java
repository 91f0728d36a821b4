package raytracer.shade;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Scene;
import raytracer.core.SceneFixtures;
import raytracer.core.Trace;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

@Tag("project")
class CheckerBoardTest {

    private static Color shadeAt(final float scale, final float x, final float y) {
        final Scene scene = SceneFixtures.scene(SceneFixtures.light(new Point(0, 0, -10)),
                SceneFixtures.object(GeomFactory.createPlane(new Vec3(0, 0, -1), Point.ORIGIN),
                        ShaderFactory.createCheckerBoard(new SingleColor(Color.BLACK), new SingleColor(Color.WHITE), scale)));
        return Trace.primary(scene, new Ray(new Point(x, y, -10), Vec3.Z)).shade();
    }

    @Test
    void shade_evenSquares_areTheFirstShader() {
        assertEquals(Color.BLACK, shadeAt(1, 0.5f, 0.5f));
        assertEquals(Color.BLACK, shadeAt(1, 1, 1));
        assertEquals(Color.BLACK, shadeAt(1, 7, 7));
    }

    @Test
    void shade_oddSquares_areTheSecondShader() {
        assertEquals(Color.WHITE, shadeAt(1, -42, 1));
        assertEquals(Color.WHITE, shadeAt(1, 0.5f, 1.5f));
    }

    @Test
    void shade_scale_setsTheSquareSize() {
        assertEquals(Color.BLACK, shadeAt(4, 0.5f, 3.5f));
        assertEquals(Color.WHITE, shadeAt(4, 0.5f, 4.5f));
    }
}
