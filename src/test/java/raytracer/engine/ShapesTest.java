package raytracer.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.math.FloatError;

/** The engine's search on its own: the tie rule, the distance range, and any-hit against nearest. */
@Tag("project")
class ShapesTest {

    /** A triangle in the plane z = z0 around the z axis, seen by rays along +z from z = 0. */
    private static void triangle(final ShapesBuilder b, final float z0) {
        b.triangle(-1, -1, z0, 0, 1, z0, 1, -1, z0);
    }

    private static Query down(final Shapes s) {
        return s.query().set(0.1f, 0.1f, 0, 0, 0, 1);
    }

    @Test
    void nearest_tiedAcrossSources_earlierSourceWins() {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        b.plane(0, 0, 2, 0, 0, -1);
        b.source();
        triangle(b, 2);
        final Shapes s = b.build();
        final Query q = down(s);

        assertTrue(s.nearest(q, 0, Float.POSITIVE_INFINITY));
        assertEquals(Kind.PLANE, q.kind());
        assertEquals(0, s.source(q.kind(), q.index()));
    }

    @Test
    void nearest_tiedAcrossSources_earlierSourceWinsWhateverItsKind() {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        triangle(b, 2);
        b.source();
        b.plane(0, 0, 2, 0, 0, -1);
        final Shapes s = b.build();
        final Query q = down(s);

        assertTrue(s.nearest(q, 0, Float.POSITIVE_INFINITY));
        assertEquals(Kind.TRIANGLE, q.kind());
        assertEquals(0, s.source(q.kind(), q.index()));
    }

    @Test
    void nearest_tiedWithinASource_partOrderDecides() {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        b.partOrder(new PartOrder(() -> new int[] { 2, 1, 0 }));
        triangle(b, 2);
        triangle(b, 2);
        triangle(b, 2);
        final Shapes s = b.build();
        final Query q = down(s);

        assertTrue(s.nearest(q, 0, Float.POSITIVE_INFINITY));
        assertEquals(2, s.part(q.kind(), q.index()));
    }

    @Test
    void nearest_tiedWithinASourceWithoutOrder_firstPartWins() {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        triangle(b, 2);
        triangle(b, 2);
        final Shapes s = b.build();
        final Query q = down(s);

        assertTrue(s.nearest(q, 0, Float.POSITIVE_INFINITY));
        assertEquals(0, s.part(q.kind(), q.index()));
    }

    @Test
    void nearest_hitExactlyAtTmax_counts() {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        triangle(b, 2);
        final Shapes s = b.build();
        final Query q = down(s);
        assertTrue(s.nearest(q, 0, Float.POSITIVE_INFINITY));
        final float t = q.t();

        assertTrue(s.nearest(down(s), 0, t));
        assertFalse(s.nearest(down(s), 0, Math.nextDown(t)));
    }

    @Test
    void nearest_closerThanTheMinimumHitDistance_misses() {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        triangle(b, FloatError.MIN_HIT_DISTANCE / 2);
        b.source();
        b.sphere(0, 0, FloatError.MIN_HIT_DISTANCE / 4, FloatError.MIN_HIT_DISTANCE / 8);
        final Shapes s = b.build();

        assertFalse(s.nearest(down(s), 0, Float.POSITIVE_INFINITY));
    }

    @Test
    void any_randomRays_agreesWithNearest() {
        final SplittableRandom r = new SplittableRandom(7);
        final ShapesBuilder b = new ShapesBuilder();
        for (int i = 0; i < 200; i++) {
            b.source();
            final float x = (float) r.nextDouble(-5, 5), y = (float) r.nextDouble(-5, 5), z = (float) r.nextDouble(-5, 5);
            if (i % 3 == 0)
                b.sphere(x, y, z, (float) r.nextDouble(0.05, 0.5));
            else
                b.triangle(x, y, z, x + (float) r.nextDouble(-1, 1), y + (float) r.nextDouble(-1, 1), z,
                        x, y + (float) r.nextDouble(-1, 1), z + (float) r.nextDouble(-1, 1));
        }
        b.source();
        b.plane(0, -6, 0, 0, 1, 0);
        final Shapes s = b.build();
        int hits = 0;
        for (int i = 0; i < 5000; i++) {
            final double dx = r.nextDouble(-1, 1), dy = r.nextDouble(-1, 1), dz = r.nextDouble(-1, 1);
            final double n = Math.sqrt(dx * dx + dy * dy + dz * dz);
            final float ox = (float) r.nextDouble(-6, 6), oy = (float) r.nextDouble(-6, 6), oz = (float) r.nextDouble(-6, 6);
            final float tmax = (float) r.nextDouble(0.5, 20);
            final Query nearest = s.query().set(ox, oy, oz, (float) (dx / n), (float) (dy / n), (float) (dz / n));
            final Query any = s.query().set(ox, oy, oz, (float) (dx / n), (float) (dy / n), (float) (dz / n));
            final boolean found = s.nearest(nearest, 0, tmax);
            if (found)
                hits++;

            assertEquals(found, s.any(any, 0, tmax), "ray " + i);
        }
        assertTrue(hits > 500 && hits < 4500, hits + " of 5000 rays hit: the test should see both");
    }
}
