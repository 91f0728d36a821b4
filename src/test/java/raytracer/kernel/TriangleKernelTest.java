package raytracer.kernel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class TriangleKernelTest {

    /** Two triangles sharing the edge from (0, 0, 5) to (1, 1, 5), in the plane z = 5. */
    private static final float[] QUAD = { 0, 0, 5, 1, 0, 5, 1, 1, 5, 0, 0, 5, 1, 1, 5, 0, 1, 5 };

    private static boolean hits(final float ox, final float oy, final float dx, final float dy, final float dz,
            final int tri, final float[] out) {
        return TriangleKernel.intersect(ox, oy, 0, dx, dy, dz, QUAD, 9 * tri, 0, Float.POSITIVE_INFINITY, out);
    }

    @Test
    void intersect_raysThroughSharedDiagonal_neverPassBetween() {
        final SplittableRandom random = new SplittableRandom(7);
        final float[] out = new float[3];
        for (int i = 0; i < 20_000; i++) {
            // A point on the diagonal, reached from a random origin near the z = 0 plane.
            final float s = (float) random.nextDouble();
            final float ox = (float) random.nextDouble(-3, 3), oy = (float) random.nextDouble(-3, 3);
            final float dx = s - ox, dy = s - oy, dz = 5;
            final float n = (float) Math.sqrt(dx * dx + dy * dy + dz * dz);

            final boolean any = hits(ox, oy, dx / n, dy / n, dz / n, 0, out) || hits(ox, oy, dx / n, dy / n, dz / n, 1, out);

            assertTrue(any, "ray from (" + ox + ", " + oy + ") through diagonal point " + s + " escaped");
        }
    }

    @Test
    void intersect_hit_reportsDistanceAndBarycentrics() {
        final float[] out = new float[3];

        assertTrue(TriangleKernel.intersect(0.75f, 0.25f, 0, 0, 0, 1, QUAD, 0, 0, Float.POSITIVE_INFINITY, out));

        assertEquals(5, out[TriangleKernel.T], 1e-6);
        assertEquals(0.5f, out[TriangleKernel.U], 1e-6);
        assertEquals(0.25f, out[TriangleKernel.V], 1e-6);
    }

    @Test
    void intersect_zeroDirection_misses() {
        assertFalse(TriangleKernel.intersect(0.5f, 0.2f, 0, 0, 0, 0, QUAD, 0, 0, Float.POSITIVE_INFINITY, new float[3]));
    }
}
