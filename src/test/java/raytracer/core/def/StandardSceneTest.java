package raytracer.core.def;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Camera;
import raytracer.core.LightSource;
import raytracer.core.PerspectiveCamera;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class StandardSceneTest {

    private final Camera cam = new PerspectiveCamera(Point.ORIGIN, Vec3.Z, Vec3.Y, 1, 1, 1);
    private final List<LightSource> lights = List.of(new PointLightSource(Point.ORIGIN, Color.WHITE));
    private final StandardScene scene = new StandardScene(cam, lights,
            new StandardObj(GeomFactory.createPlane(Vec3.Z, new Point(0, 0, 3)), new SingleColor(Color.RED)));

    @Test
    void getters_returnConstructorArguments_andBlackBackground() {
        assertSame(cam, scene.getCamera());
        assertSame(lights, scene.getLightSources());
        assertEquals(Color.BLACK, scene.getBackground());
    }

    @Test
    void hit_ahead_isFound() {
        assertTrue(scene.hit(new Ray(Point.ORIGIN, Vec3.Z)).hits());
    }

    @Test
    void hit_behind_isNotFound() {
        assertFalse(scene.hit(new Ray(Point.ORIGIN, new Vec3(0, 0, -1))).hits());
    }
}
