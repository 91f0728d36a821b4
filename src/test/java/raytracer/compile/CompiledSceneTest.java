package raytracer.compile;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Camera;
import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Scene;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class CompiledSceneTest {

    private final Camera camera = new PerspectiveCamera(Point.ORIGIN, Vec3.Z, Vec3.Y, 1, 1, 1);
    private final List<LightSource> lights = List.of(new PointLightSource(new Point(0, 5, 0), Color.WHITE));

    @Test
    void of_standardScene_keepsCameraLightsAndBackground() {
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(new StandardObj(GeomFactory.createSphere(new Point(0, 0, 5), 1), new SingleColor(Color.RED)));

        final Scene compiled = CompiledScene.of(new StandardScene(camera, lights, accel));

        assertSame(camera, compiled.getCamera());
        assertSame(lights, compiled.getLightSources());
        assertEquals(Color.BLACK, compiled.getBackground());
        assertEquals(4f, compiled.hit(new Ray(Point.ORIGIN, Vec3.Z)).getParameter());
    }

    @Test
    void of_otherScene_isNotCompiled() {
        final Scene own = new Scene() {
            @Override
            public Color getBackground() {
                return Color.BLUE;
            }

            @Override
            public Camera getCamera() {
                return camera;
            }

            @Override
            public java.util.Collection<LightSource> getLightSources() {
                return lights;
            }

            @Override
            public Hit hit(final Ray ray) {
                return Hit.No.get();
            }
        };

        assertNull(CompiledScene.of(own));
    }

    @Test
    void of_lightWithoutLocation_isNotCompiled() {
        // The course takes it and fails only when a shader asks the light; so does the course's path.
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(new StandardObj(GeomFactory.createSphere(new Point(0, 0, 5), 1), new SingleColor(Color.RED)));
        final List<LightSource> broken = List.of(new PointLightSource(null, Color.WHITE));

        final StandardScene scene = new StandardScene(camera, broken, accel);

        assertNull(CompiledScene.of(scene));
        assertEquals("[PointLightSource without a location]", SceneCompiler.foreignClasses(scene).toString());
    }

    @Test
    void of_nullLightList_isNotCompiled() {
        final SimpleAccelerator accel = new SimpleAccelerator();

        assertNull(CompiledScene.of(new StandardScene(camera, null, accel)));
    }

    @Test
    void occluded_blockerBeforeOrBeyondTheDistance() {
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(new StandardObj(GeomFactory.createSphere(new Point(0, 0, 5), 1), new SingleColor(Color.RED)));
        final Scene compiled = CompiledScene.of(new StandardScene(camera, lights, accel));
        final Ray ray = new Ray(Point.ORIGIN, Vec3.Z);

        assertTrue(compiled.occluded(ray, 4.5f));
        assertTrue(!compiled.occluded(ray, 3.5f));
        assertTrue(!compiled.occluded(ray, 4f), "a blocker exactly at the distance does not block");
    }
}
