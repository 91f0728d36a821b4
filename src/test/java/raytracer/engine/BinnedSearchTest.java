package raytracer.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.accel.RadialBins;

/**
 * Searches through {@link RadialBins} answer what the tree answers, to the bit: the same shape and
 * distance for rays from the centre, the same boolean for rays towards it, also for rays aimed
 * exactly at the shapes' vertices and edges, where a shape's image meets a cell's border.
 */
@Tag("project")
class BinnedSearchTest {

    private static final float INF = Float.POSITIVE_INFINITY;

    /** A mesh of touching triangles (shared vertices and edges) and some spheres, all beyond z = 5. */
    private static Shapes scene(final long seed, final int grid) {
        final SplittableRandom random = new SplittableRandom(seed);
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        final float[][] height = new float[grid + 1][grid + 1];
        for (final float[] row : height)
            for (int j = 0; j <= grid; j++)
                row[j] = (float) random.nextDouble(8, 12);
        for (int i = 0; i < grid; i++)
            for (int j = 0; j < grid; j++) {
                final float x0 = i - grid / 2f, x1 = x0 + 1, y0 = j - grid / 2f, y1 = y0 + 1;
                b.triangle(x0, y0, height[i][j], x1, y0, height[i + 1][j], x1, y1, height[i + 1][j + 1]);
                b.triangle(x0, y0, height[i][j], x1, y1, height[i + 1][j + 1], x0, y1, height[i][j + 1]);
            }
        b.source();
        for (int s = 0; s < 20; s++)
            b.sphere((float) random.nextDouble(-grid / 2.0, grid / 2.0), (float) random.nextDouble(-grid / 2.0, grid / 2.0),
                    (float) random.nextDouble(6, 14), (float) random.nextDouble(0.1, 1.5));
        return b.build();
    }

    /** Targets that put rays on shape borders: every vertex, every edge's midpoint, and random points. */
    private static float[][] targets(final Shapes shapes, final SplittableRandom random, final int randomCount) {
        final float[] v = shapes.data(Kind.TRIANGLE);
        final float[][] t = new float[v.length / 3 + v.length / 3 + randomCount][];
        int n = 0;
        for (int i = 0; i < v.length; i += 3)
            t[n++] = new float[] { v[i], v[i + 1], v[i + 2] };
        for (int i = 0; i < v.length; i += 9)
            for (int e = 0; e < 3; e++) {
                final int p = i + 3 * e, q = i + 3 * ((e + 1) % 3);
                t[n++] = new float[] { (v[p] + v[q]) / 2, (v[p + 1] + v[q + 1]) / 2, (v[p + 2] + v[q + 2]) / 2 };
            }
        while (n < t.length)
            t[n++] = new float[] { (float) random.nextDouble(-12, 12), (float) random.nextDouble(-12, 12),
                    (float) random.nextDouble(6, 14) };
        return t;
    }

    private static Query aimed(final Shapes shapes, final float[] from, final float[] at) {
        final float dx = at[0] - from[0], dy = at[1] - from[1], dz = at[2] - from[2];
        final float inv = (float) (1 / Math.sqrt((double) dx * dx + (double) dy * dy + (double) dz * dz));
        return shapes.query().set(from[0], from[1], from[2], inv * dx, inv * dy, inv * dz);
    }

    @Test
    void nearest_raysFromTheCentre_findTheTreesShapeAndDistance() {
        final Shapes shapes = scene(1, 24);
        final float[] eye = { 0.3f, -0.2f, -4 };
        final RadialBins bins = shapes.binsAround(eye[0], eye[1], eye[2]);
        assertNotNull(bins);
        int hits = 0;
        for (final float[] target : targets(shapes, new SplittableRandom(2), 4000)) {
            final Query tree = aimed(shapes, eye, target), binned = aimed(shapes, eye, target);

            final boolean a = shapes.nearest(tree, 0, INF), b = shapes.nearest(binned, 0, INF, bins);

            assertEquals(a, b);
            assertEquals(tree.kind(), binned.kind());
            assertEquals(tree.index(), binned.index());
            assertEquals(Float.floatToRawIntBits(tree.t()), Float.floatToRawIntBits(binned.t()));
            hits += a ? 1 : 0;
        }
        assertTrue(hits > 3000, hits + " hits: the rays should mostly hit");
    }

    @Test
    void any_raysTowardsTheCentre_answerAsTheTree() {
        final Shapes shapes = scene(3, 24);
        final float[] light = { -20, 15, -10 };
        final RadialBins bins = shapes.binsAround(light[0], light[1], light[2]);
        assertNotNull(bins);
        // From points on and near the shapes towards the light.
        assertShadowRaysAgree(shapes, light, bins, targets(shapes, new SplittableRandom(4), 4000));
    }

    /**
     * Rays from each point towards the light, stopping just short of it, answer through the bins
     * as through the tree; and between a tenth and nine tenths of them are blocked.
     */
    private static void assertShadowRaysAgree(final Shapes shapes, final float[] light, final RadialBins bins,
            final float[][] froms) {
        int blocked = 0;
        for (final float[] from : froms) {
            final Query tree = aimed(shapes, from, light), binned = aimed(shapes, from, light);
            final float distance = (float) Math.sqrt(square(light[0] - from[0]) + square(light[1] - from[1])
                    + square(light[2] - from[2]));

            final boolean a = shapes.any(tree, 0, Math.nextDown(distance));
            final boolean b = shapes.any(binned, 0, Math.nextDown(distance), bins);

            assertEquals(a, b, () -> "from " + from[0] + ", " + from[1] + ", " + from[2]);
            blocked += a ? 1 : 0;
        }
        final int total = froms.length;
        assertTrue(blocked > total / 10 && blocked < total - total / 10, blocked + " of " + total + " blocked");
    }

    @Test
    void nearest_raysAtALoneTrianglesCornersAndEdges_hitItAsTheTreeDoes() {
        // The triangle's image is the whole grid: its borders are the grid's.
        final SplittableRandom random = new SplittableRandom(5);
        int hits = 0, rays = 0;
        for (int n = 0; n < 200; n++) {
            final ShapesBuilder b = new ShapesBuilder();
            b.source();
            final float[] v = new float[9];
            for (int i = 0; i < 9; i++)
                v[i] = (float) (i % 3 == 2 ? random.nextDouble(3, 30) : random.nextDouble(-10, 10));
            b.triangle(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
            final Shapes shapes = b.build();
            final float[] eye = { (float) random.nextDouble(-1, 1), (float) random.nextDouble(-1, 1), 0 };
            final RadialBins bins = shapes.binsAround(eye[0], eye[1], eye[2]);
            assertNotNull(bins, "triangle " + n + ": it lies beyond the eye, so it is binned");
            for (final float[] target : targets(shapes, random, 0)) {
                final Query tree = aimed(shapes, eye, target), binned = aimed(shapes, eye, target);

                final boolean hit = shapes.nearest(tree, 0, INF);

                assertEquals(hit, shapes.nearest(binned, 0, INF, bins));
                assertEquals(Float.floatToRawIntBits(tree.t()), Float.floatToRawIntBits(binned.t()));
                hits += hit ? 1 : 0;
                rays++;
            }
        }
        // Rounded to float, a ray at a corner or an edge passes inside or outside: some of each.
        assertTrue(hits > rays / 5 && hits < rays - rays / 5, hits + " of " + rays + " rays hit");
    }

    /** Long thin triangles across the view in every direction: their boxes hold many cells their images miss. */
    private static Shapes slivers(final SplittableRandom random, final int count) {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        for (int n = 0; n < count; n++) {
            final double angle = random.nextDouble(0, Math.PI), cos = Math.cos(angle), sin = Math.sin(angle);
            final double x = random.nextDouble(-5, 5), y = random.nextDouble(-5, 5), z = random.nextDouble(8, 12);
            final double length = random.nextDouble(3, 10), width = random.nextDouble(0.01, 0.3);
            b.triangle((float) (x - length * cos), (float) (y - length * sin), (float) z, (float) (x + length * cos),
                    (float) (y + length * sin), (float) (z + random.nextDouble(-1, 1)), (float) (x - width * sin),
                    (float) (y + width * cos), (float) (z + random.nextDouble(-1, 1)));
        }
        return b.build();
    }

    /** Points on the triangles' edges at random fractions: the rays through them meet cell borders anywhere. */
    private static float[][] onEdges(final Shapes shapes, final SplittableRandom random) {
        final float[] v = shapes.data(Kind.TRIANGLE);
        final float[][] t = new float[v.length / 3 * 4][];
        int n = 0;
        for (int i = 0; i < v.length; i += 9)
            for (int e = 0; e < 3; e++) {
                final int p = i + 3 * e, q = i + 3 * ((e + 1) % 3);
                for (int k = 0; k < 4; k++) {
                    final float f = (float) random.nextDouble();
                    t[n++] = new float[] { v[p] + f * (v[q] - v[p]), v[p + 1] + f * (v[q + 1] - v[p + 1]),
                            v[p + 2] + f * (v[q + 2] - v[p + 2]) };
                }
            }
        return t;
    }

    @Test
    void nearest_raysAlongThinTrianglesEdges_findTheTreesShapeAndDistance() {
        final SplittableRandom random = new SplittableRandom(6);
        final Shapes shapes = slivers(random, 300);
        final float[] eye = { 0.1f, 0.2f, -3 };
        final RadialBins bins = shapes.binsAround(eye[0], eye[1], eye[2]);
        assertNotNull(bins);
        int hits = 0;
        for (final float[] target : onEdges(shapes, random)) {
            final Query tree = aimed(shapes, eye, target), binned = aimed(shapes, eye, target);

            final boolean a = shapes.nearest(tree, 0, INF), b = shapes.nearest(binned, 0, INF, bins);

            assertEquals(a, b);
            assertEquals(tree.index(), binned.index());
            assertEquals(Float.floatToRawIntBits(tree.t()), Float.floatToRawIntBits(binned.t()));
            hits += a ? 1 : 0;
        }
        assertTrue(hits > 1000, hits + " hits: rays through edges should mostly hit");
    }

    @Test
    void any_raysFromThinTrianglesEdgesTowardsTheCentre_answerAsTheTree() {
        final SplittableRandom random = new SplittableRandom(7);
        final Shapes shapes = slivers(random, 300);
        final float[] light = { 3, -2, -15 };
        final RadialBins bins = shapes.binsAround(light[0], light[1], light[2]);
        assertNotNull(bins);
        // From a little behind each edge point, so that the edge's own triangle may block the ray.
        final float[][] froms = onEdges(shapes, random);
        for (final float[] p : froms) {
            p[0] *= 1.001f;
            p[1] *= 1.001f;
            p[2] += 0.5f;
        }
        assertShadowRaysAgree(shapes, light, bins, froms);
    }

    @Test
    void nearest_rayJustBelowARowBorderOfAGridReachingFarOut_findsTheTreesHit() {
        // Two tiny triangles far out on either side make the grid's v reach about ±1e11: placing a
        // point in a row then rounds relative to that, not to the point's own v (about 1.39).
        final float yT = 1.3938829f;
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        b.triangle(0, -100000f, 1e-6f, 1e-3f, -100000f, 1e-6f, 0, -100000f, 2e-6f);
        b.triangle(0, 100007.99f, 1.0000799E-6f, 1e-3f, 100007.99f, 1.0000799E-6f, 0, 100007.99f, 2 * 1.0000799E-6f);
        b.triangle(0, yT, 1, 0.5f, yT, 1, 0, yT - 0.5f, 1);
        final Shapes shapes = b.build();
        final RadialBins bins = shapes.binsAround(0, 0, 0);
        assertNotNull(bins);
        final float[] eye = { 0, 0, 0 }, target = { 0.1f, Math.nextDown(yT), 1 };
        final Query tree = aimed(shapes, eye, target), binned = aimed(shapes, eye, target);

        assertTrue(shapes.nearest(tree, 0, INF));
        assertTrue(shapes.nearest(binned, 0, INF, bins));
        assertEquals(tree.index(), binned.index());
    }

    @Test
    void nearest_centreInsideASphere_testsItEverywhere() {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        b.sphere(0, 0, 0, 2);
        b.sphere(0, 0, 10, 1);
        final Shapes shapes = b.build();
        final RadialBins bins = shapes.binsAround(0, 0, 0);
        assertNotNull(bins);

        final Query tree = shapes.query().set(0, 0, 0, 0, 0, 1), binned = shapes.query().set(0, 0, 0, 0, 0, 1);

        assertEquals(shapes.nearest(tree, 0, INF), shapes.nearest(binned, 0, INF, bins));
        assertEquals(tree.index(), binned.index());
        assertEquals(1, bins.everywhere().length);
    }

    private static double square(final double x) {
        return x * x;
    }
}
