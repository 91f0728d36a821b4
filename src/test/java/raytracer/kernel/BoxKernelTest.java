package raytracer.kernel;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class BoxKernelTest {

    private static final float INF = Float.POSITIVE_INFINITY;

    @Test
    void hits_rayExactlyAlongAnEdge_isHit() {
        assertTrue(hits(new float[] { 0, 0, 0, 1, 1, 1 }, 0, 0, -1, INF, INF, 1, 0, INF));
    }

    @Test
    void hits_boundsOfAHitTriangle_areHitUpToTheTriangleDistance() {
        final SplittableRandom random = new SplittableRandom(11);
        final float[] tri = new float[9], out = new float[3];
        int checked = 0;
        for (int i = 0; i < 50_000; i++) {
            final float scale = (float) Math.pow(10, random.nextInt(-2, 5));
            for (int k = 0; k < 9; k++)
                tri[k] = (float) random.nextDouble(-1, 1) * scale;
            // Every third triangle lies in an axis plane, so its box is flat.
            if (i % 3 == 0)
                tri[2] = tri[5] = tri[8];
            final float ox = (float) random.nextDouble(-3, 3) * scale, oy = (float) random.nextDouble(-3, 3) * scale,
                    oz = (float) random.nextDouble(-3, 3) * scale;
            final float a = (float) random.nextDouble(), b = (float) random.nextDouble(0, 1 - a);
            float dx = tri[0] + a * (tri[3] - tri[0]) + b * (tri[6] - tri[0]) - ox;
            float dy = tri[1] + a * (tri[4] - tri[1]) + b * (tri[7] - tri[1]) - oy;
            float dz = tri[2] + a * (tri[5] - tri[2]) + b * (tri[8] - tri[2]) - oz;
            final float n = (float) Math.sqrt(dx * dx + dy * dy + dz * dz);
            dx /= n;
            dy /= n;
            dz /= n;
            if (!TriangleKernel.intersect(ox, oy, oz, dx, dy, dz, tri, 0, 0, INF, out))
                continue;
            checked++;
            final float t = out[TriangleKernel.T];

            final boolean boxHit = hits(new float[] { min(tri, 0), min(tri, 1), min(tri, 2), max(tri, 0), max(tri, 1),
                    max(tri, 2) }, ox, oy, oz, 1 / dx, 1 / dy, 1 / dz, 0, t);

            assertTrue(boxHit, "box of a triangle hit at t = " + t + " was missed (case " + i + ")");
        }
        assertTrue(checked > 40_000, "only " + checked + " rays hit their triangle");
    }

    private static boolean hits(final float[] box, final float ox, final float oy, final float oz, final float ix,
            final float iy, final float iz, final float tmin, final float tmax) {
        return BoxKernel.hits(box, 0, ix < 0 ? 3 : 0, iy < 0 ? 4 : 1, iz < 0 ? 5 : 2, ox, oy, oz, ix, iy, iz, tmin, tmax);
    }

    private static float min(final float[] v, final int k) {
        return Math.min(v[k], Math.min(v[k + 3], v[k + 6]));
    }

    private static float max(final float[] v, final int k) {
        return Math.max(v[k], Math.max(v[k + 3], v[k + 6]));
    }
}
