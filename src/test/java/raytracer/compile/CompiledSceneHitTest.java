package raytracer.compile;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.Bits;
import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.PerspectiveCamera;
import raytracer.core.def.BVH;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.engine.Shapes;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class CompiledSceneHitTest {

    private static final SingleColor WHITE = new SingleColor(Color.WHITE);

    private static float coordinate(final SplittableRandom random) {
        return (float) random.nextDouble(-20, 20);
    }

    private static SimpleAccelerator randomScene(final long seed) {
        final SplittableRandom random = new SplittableRandom(seed);
        final SimpleAccelerator root = new SimpleAccelerator();
        final BVH bvh = new BVH();
        for (int i = 0; i < 600; i++) {
            final Point a = new Point(coordinate(random), coordinate(random), coordinate(random));
            final Obj o = i % 7 == 0 ? new StandardObj(GeomFactory.createSphere(a, (float) random.nextDouble(0.2, 2)), WHITE)
                    : new StandardObj(GeomFactory.createTriangle(a,
                                    a.add(new Vec3((float) random.nextDouble(-3, 3), (float) random.nextDouble(-3, 3),
                                            (float) random.nextDouble(-3, 3))),
                                    a.add(new Vec3((float) random.nextDouble(-3, 3), (float) random.nextDouble(-3, 3),
                                            (float) random.nextDouble(-3, 3)))),
                                    WHITE);
            (i % 2 == 0 ? root : bvh).add(o);
        }
        bvh.buildBVH();
        root.add(bvh);
        root.add(new StandardObj(GeomFactory.createPlane(new Vec3(0.1f, 1, 0), new Point(0, -25, 0)), WHITE));
        return root;
    }

    private static Ray randomRay(final SplittableRandom random) {
        final Point o = new Point((float) random.nextDouble(-40, 40), (float) random.nextDouble(-10, 40),
                (float) random.nextDouble(-40, 40));
        final Point target = new Point(coordinate(random), coordinate(random), coordinate(random));
        return new Ray(o, target.sub(o).normalized());
    }

    @Test
    void hit_randomRays_sameHitAsTheCoursePath() {
        final SimpleAccelerator scene = randomScene(1);
        final CompiledScene compiled = compiled(scene);
        final SplittableRandom random = new SplittableRandom(2);
        int hits = 0;
        for (int i = 0; i < 5000; i++) {
            final Ray ray = randomRay(random);

            final Hit expected = scene.hit(ray, null, 0, Float.POSITIVE_INFINITY);
            final Hit actual = compiled.hit(ray);

            assertEquals(expected.hits(), actual.hits(), "ray " + i);
            if (!expected.hits())
                continue;
            hits++;
            assertEquals(expected.getParameter(), actual.getParameter(), "distance of ray " + i);
            assertSame(expected.get(), actual.get(), "object of ray " + i);
            Bits.assertBitsEqual(expected.getPoint(), actual.getPoint(), "point of ray " + i);
            Bits.assertBitsEqual(expected.getPointError(), actual.getPointError(), "point error of ray " + i);
            Bits.assertBitsEqual(expected.getNormal(), actual.getNormal(), "normal of ray " + i);
            Bits.assertBitsEqual(expected.getUV(), actual.getUV(), "uv of ray " + i);
        }
        assertTrue(hits > 2500, "only " + hits + " hits");
    }

    @Test
    void occluded_randomSegments_agreesWithTheNearestHit() {
        final SimpleAccelerator scene = randomScene(3);
        final CompiledScene compiled = compiled(scene);
        final SplittableRandom random = new SplittableRandom(4);
        for (int i = 0; i < 5000; i++) {
            final Ray ray = randomRay(random);
            final float distance = (float) random.nextDouble(1, 60);
            final Hit nearest = scene.hit(ray, null, 0, Float.POSITIVE_INFINITY);

            final boolean blocked = compiled.occluded(ray, distance);

            assertEquals(nearest.hits() && nearest.getParameter() < distance, blocked, "ray " + i);
        }
    }

    @Test
    void of_randomScene_countsWhatItCompiled() {
        final Shapes g = compiled(randomScene(5)).shapes();

        // Of the 600 objects, i % 7 == 0 (86) are spheres.
        assertEquals(1, g.planeCount());
        assertEquals(600 - 86, g.triangleCount());
        assertEquals(86, g.sphereCount());
        assertTrue(g.unbounded());
    }

    @Test
    void of_sceneWithAUsersObject_isNotCompiledAndNamesItsClass() {
        final SimpleAccelerator accel = randomScene(6);
        accel.add(new RandomScenes.UserBall(Point.ORIGIN, 1));
        final StandardScene scene = new StandardScene(new PerspectiveCamera(Point.ORIGIN, Vec3.Z, Vec3.Y, 1, 1, 1),
                List.of(), accel);

        assertNull(CompiledScene.of(scene));
        assertEquals(Set.of("UserBall"), CompiledScene.uncompiled(scene));
    }

    @Test
    void of_sceneWithANull_isNotCompiled() {
        final SimpleAccelerator accel = randomScene(7);
        accel.add(null);

        assertNull(compiled(accel));
    }

    @Test
    void hit_emptyScene_misses() {
        assertFalse(compiled(new SimpleAccelerator()).hit(new Ray(Point.ORIGIN, Vec3.Z)).hits());
    }

    private static CompiledScene compiled(final SimpleAccelerator accel) {
        return CompiledScene.of(new StandardScene(new PerspectiveCamera(Point.ORIGIN, Vec3.Z, Vec3.Y, 1, 1, 1),
                List.of(), accel));
    }
}
