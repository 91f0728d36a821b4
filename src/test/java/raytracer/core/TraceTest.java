package raytracer.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class TraceTest {

    private final Scene scene = SceneFixtures.scene(SceneFixtures.light(new Point(0, 0, -10)),
            SceneFixtures.object(GeomFactory.createPlane(new Vec3(0, 0, -1), Point.ORIGIN), new SingleColor(Color.RED)));
    private final Ray towardsPlane = new Ray(new Point(0, 0, -5), Vec3.Z);

    @Test
    void primary_isGenerationZeroWithItsRayAndScene() {
        final Trace t = Trace.primary(scene, towardsPlane);

        assertEquals(0, t.getGen());
        assertEquals(towardsPlane, t.getRay());
        assertEquals(scene, t.getScene());
    }

    @Test
    void shade_hit_isTheObjectsColour() {
        assertEquals(Color.RED, Trace.primary(scene, towardsPlane).shade());
    }

    @Test
    void shade_miss_isTheBackground() {
        final Trace t = Trace.primary(scene, new Ray(new Point(0, 0, -5), new Vec3(0, 0, -1)));

        assertFalse(t.getHit().hits());
        assertEquals(Color.BLACK, t.shade());
    }

    @Test
    void spawn_addsOneGeneration() {
        final Trace t = Trace.primary(scene, towardsPlane).spawn(new Point(0, 0, -5), Vec3.Z);

        assertEquals(1, t.getGen());
        assertTrue(t.getHit().hits());
    }

    @Test
    void spawn_beyondDepth_terminatesBlackWithoutHit() {
        Trace t = Trace.primary(scene, towardsPlane);
        for (int gen = 1; gen <= Trace.DEPTH; gen++)
            t = t.spawn(new Point(0, 0, -5), Vec3.Z);
        assertTrue(t.getHit().hits(), "generation DEPTH is still traced");

        final Trace beyond = t.spawn(new Point(0, 0, -5), Vec3.Z);

        assertEquals(Trace.DEPTH + 1, beyond.getGen());
        assertFalse(beyond.getHit().hits());
        assertEquals(Color.BLACK, beyond.shade());
    }

    @Test
    void spawnFromHit_leavesTheSurface() {
        final Trace t = Trace.primary(scene, towardsPlane);

        final Trace back = t.spawn(t.getHit(), new Vec3(0, 0, -1));

        assertTrue(back.getRay().base().z() < 0);
        assertFalse(back.getHit().hits());
    }
}
