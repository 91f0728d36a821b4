package raytracer.shade;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Obj;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * Shadow rays at every scale: a lit surface never shadows itself (no acne), and an object between a
 * surface and the light always does (no leaks). Diffuse white Phong without ambient, so a sample is
 * black exactly when it is shadowed.
 */
@Tag("project")
class ShadowStressTest {

    private static final Shader DIFFUSE = ShaderFactory.createPhong(new SingleColor(Color.WHITE), Color.BLACK, 1, 0, 1);
    private static final int SAMPLES = 4000;

    private static Vec3 randomUnit(final SplittableRandom random) {
        while (true) {
            final Vec3 v = new Vec3((float) random.nextDouble(-1, 1), (float) random.nextDouble(-1, 1),
                    (float) random.nextDouble(-1, 1));
            final float s = v.sdot();
            if (s > 0.01f && s <= 1)
                return v.normalized();
        }
    }

    private static Scene scene(final Point light, final Obj... objects) {
        final SimpleAccelerator accel = new SimpleAccelerator();
        for (final Obj o : objects)
            accel.add(o);
        final List<LightSource> lights = List.of(new PointLightSource(light, Color.WHITE));
        return new StandardScene(new PerspectiveCamera(Point.ORIGIN, Vec3.Z, Vec3.Y, 1, 1, 1), lights, accel);
    }

    /** Shoots at random points of the sphere facing the light; counts black ones and lit ones. */
    private static int[] shootSphere(final Scene scene, final Point c, final float r, final Point light,
            final long seed) {
        final SplittableRandom random = new SplittableRandom(seed);
        int black = 0, checked = 0;
        for (int i = 0; i < SAMPLES; i++) {
            final Vec3 m = randomUnit(random);
            final Ray ray = new Ray(c.add(m.scale(3 * r)), m.neg());
            final Hit h = scene.hit(ray);
            if (!h.hits())
                continue;
            final float cos = h.getNormal().dot(light.sub(h.getPoint()).normalized());
            if (cos <= 0.3f)
                continue;
            checked++;
            if (Trace.primary(scene, ray).shade().equals(Color.BLACK))
                black++;
        }
        return new int[] { black, checked };
    }

    @ParameterizedTest(name = "radius {0} at offset {1}")
    @CsvSource({ "0.01, 0", "0.01, 1e2", "0.01, 1e4", "0.01, 1e5", "1, 0", "1, 1e4", "1, 1e5", "100, 0", "100, 1e4",
            "100, 1e5" })
    void shade_litSphere_neverShadowsItself(final float r, final float offset) {
        final Point c = new Point(offset, -offset, offset / 2);
        final Point light = c.add(new Vec3(7, 11, -5).scale(r));
        final Scene scene = scene(light, new StandardObj(GeomFactory.createSphere(c, r), DIFFUSE));

        final int[] result = shootSphere(scene, c, r, light, 1);

        assertTrue(result[1] > SAMPLES / 5, "only " + result[1] + " samples faced the light");
        assertEquals(0, result[0], "falsely shadowed of " + result[1] + " lit samples");
    }

    @ParameterizedTest(name = "radius {0} at offset {1}")
    @CsvSource({ "0.01, 0", "0.01, 1e4", "1, 0", "1, 1e4", "1, 1e5", "100, 0", "100, 1e4" })
    void shade_sphereBehindAnOccluder_isAlwaysShadowed(final float r, final float offset) {
        final Point c = new Point(offset, offset, -offset);
        final Point light = c.add(new Vec3(0, 10 * r, 0));
        // A wide slab of a sphere halfway to the light covers the whole lit cap.
        final Obj occluder = new StandardObj(GeomFactory.createSphere(c.add(new Vec3(0, 5 * r, 0)), 2 * r),
                new SingleColor(Color.RED));
        final Scene scene = scene(light, new StandardObj(GeomFactory.createSphere(c, r), DIFFUSE), occluder);
        final SplittableRandom random = new SplittableRandom(2);
        int leaks = 0, checked = 0;
        for (int i = 0; i < SAMPLES; i++) {
            final Vec3 m = randomUnit(random);
            if (m.y() < 0.3f)
                continue;
            // From the side, below the occluder, straight at the sphere's lit cap.
            final Point p = c.add(m.scale(r));
            final Vec3 side = new Vec3(m.x(), 0, m.z());
            if (side.sdot() < 0.01f)
                continue;
            final Ray ray = new Ray(p.add(side.normalized().scale(2.5f * r)), side.normalized().neg());
            final Hit h = scene.hit(ray);
            if (!h.hits() || h.getNormal().dot(light.sub(h.getPoint()).normalized()) <= 0)
                continue;
            checked++;
            if (!Trace.primary(scene, ray).shade().equals(Color.BLACK))
                leaks++;
        }

        assertTrue(checked > 100, "only " + checked + " samples checked");
        assertEquals(0, leaks, "light leaks of " + checked + " shadowed samples");
    }

    @ParameterizedTest(name = "elevation {0} rad at offset {1}")
    @CsvSource({ "0.001, 0", "0.01, 0", "0.001, 1e4", "0.01, 1e4", "0.1, 1e4", "0.01, 1e5" })
    void shade_planeLitAtGrazingAngle_hasNoAcne(final double elevation, final float offset) {
        final Point supp = new Point(offset, offset, offset);
        final Vec3 n = new Vec3(0.3f, 1, -0.2f).normalized();
        final Vec3 along = n.cross(Vec3.X).normalized();
        final Point light = supp.add(along.scale((float) (1000 * Math.cos(elevation)))
                .add(n.scale((float) (1000 * Math.sin(elevation)))));
        final Scene scene = scene(light, new StandardObj(GeomFactory.createPlane(n, supp), DIFFUSE));
        final SplittableRandom random = new SplittableRandom(3);
        int black = 0, checked = 0;
        for (int i = 0; i < SAMPLES; i++) {
            final Point p = supp.add(along.scale((float) random.nextDouble(-50, 50)))
                    .add(n.cross(along).scale((float) random.nextDouble(-50, 50)));
            final Ray ray = new Ray(p.add(n.scale(10)).add(along.scale(3)), p.add(n.scale(10)).add(along.scale(3))
                    .sub(p).neg().normalized());
            final Hit h = scene.hit(ray);
            if (!h.hits() || h.getNormal().dot(light.sub(h.getPoint()).normalized()) <= 0)
                continue;
            checked++;
            if (Trace.primary(scene, ray).shade().equals(Color.BLACK))
                black++;
        }

        assertTrue(checked > SAMPLES / 2, "only " + checked + " samples checked");
        assertEquals(0, black, "acne of " + checked + " lit samples");
    }
}
