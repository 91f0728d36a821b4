package raytracer.shade;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.LightSource;
import raytracer.core.Obj;
import raytracer.core.Scene;
import raytracer.core.SceneFixtures;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

@Tag("project")
class PhongTest {

    private static final LightSource[] LIGHT = SceneFixtures.light(new Point(0, 0, -10));

    private static Color shadeWall(final Shader phong, final float x, final Obj... others) {
        final Obj[] objects = new Obj[others.length + 1];
        objects[0] = SceneFixtures.object(SceneFixtures.phongWall(), phong);
        System.arraycopy(others, 0, objects, 1, others.length);
        final Scene scene = SceneFixtures.scene(LIGHT, objects);
        return Trace.primary(scene, new Ray(new Point(x, 0, -10), Vec3.Z)).shade();
    }

    private static void assertColor(final Color expected, final Color actual) {
        assertEquals(expected.x(), actual.x(), 0.01, "red of " + actual);
        assertEquals(expected.y(), actual.y(), 0.01, "green of " + actual);
        assertEquals(expected.z(), actual.z(), 0.01, "blue of " + actual);
    }

    @Test
    void shade_allCoefficientsZero_isAmbient() {
        final Shader p = ShaderFactory.createPhong(new SingleColor(Color.MAGENTA), Color.BLACK, 0, 0, 0);

        assertColor(Color.BLACK, shadeWall(p, 0.5f));
    }

    @Test
    void shade_diffuse_isColourTimesCosine() {
        final Shader p = ShaderFactory.createPhong(new SingleColor(Color.MAGENTA), Color.BLACK, 1, 0, 0);

        assertColor(new Color(0.9988f, 0, 0.9988f), shadeWall(p, 0.5f));
        assertColor(new Color(0.7071f, 0, 0.7071f), shadeWall(p, 10));
        assertColor(new Color(0.1414f, 0, 0.1414f), shadeWall(p, 70));
    }

    @Test
    void shade_specularShininessZero_isFullLightColour() {
        final Shader p = ShaderFactory.createPhong(new SingleColor(Color.YELLOW), Color.BLACK, 0, 1, 0);

        assertColor(Color.WHITE, shadeWall(p, 0.5f));
        assertColor(Color.WHITE, shadeWall(p, 70));
    }

    @Test
    void shade_specular_isReflectedViewDotLightPowered() {
        final Shader p = ShaderFactory.createPhong(new SingleColor(Color.BLACK), Color.BLACK, 0, 1, 2);

        // At x = 10 the mirrored view ray (0, 0, −1) and the light direction enclose 45°.
        assertColor(new Color(0.5f, 0.5f, 0.5f), shadeWall(p, 10));
    }

    @Test
    void shade_ambient_isAdded() {
        final Shader p = ShaderFactory.createPhong(new SingleColor(Color.RED), new Color(0.1f, 0.2f, 0.3f), 0, 0, 0);

        assertColor(new Color(0.1f, 0.2f, 0.3f), shadeWall(p, 3));
    }

    @Test
    void shade_occluderBetweenSurfaceAndLight_leavesOnlyAmbient() {
        final Shader p = ShaderFactory.createPhong(new SingleColor(Color.WHITE), new Color(0.05f, 0.05f, 0.05f), 1, 1, 10);
        final Obj blocker = SceneFixtures.object(GeomFactory.createSphere(new Point(5, 0, -5), 1),
                new SingleColor(Color.RED));

        // From (10, 0, 0) the light at (0, 0, −10) is behind the sphere at (5, 0, −5).
        assertColor(new Color(0.05f, 0.05f, 0.05f), shadeWall(p, 10, blocker));
    }

    @Test
    void shade_occluderBeyondTheLight_doesNotShadow() {
        final Shader p = ShaderFactory.createPhong(new SingleColor(Color.WHITE), Color.BLACK, 1, 0, 0);
        final Obj beyond = SceneFixtures.object(GeomFactory.createSphere(new Point(-10, 0, -20), 1),
                new SingleColor(Color.RED));

        assertColor(new Color(0.7071f, 0.7071f, 0.7071f), shadeWall(p, 10, beyond));
    }

    @Test
    void shade_lightBehindTheSurface_contributesNothing() {
        final Shader p = ShaderFactory.createPhong(new SingleColor(Color.WHITE), Color.BLACK, 1, 1, 1);
        final Scene scene = SceneFixtures.scene(SceneFixtures.light(new Point(0, 0, 10)),
                SceneFixtures.object(SceneFixtures.phongWall(), p));

        assertColor(Color.BLACK, Trace.primary(scene, new Ray(new Point(1, 0, -10), Vec3.Z)).shade());
    }
}
