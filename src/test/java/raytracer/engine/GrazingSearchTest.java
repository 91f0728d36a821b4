package raytracer.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.accel.RadialBins;
import raytracer.kernel.GrazingRays;

/**
 * Rays that graze a shape at any scale ({@link GrazingRays}) find through the tree and through
 * bins around their origin exactly what the shape's kernel finds, and shadow rays through bins
 * around a light beyond the shape answer as the kernel: no search loses a hit to a box.
 */
@Tag("project")
class GrazingSearchTest {

    private static final float INF = Float.POSITIVE_INFINITY;

    /** What the searches found, compared with the kernel's distance t (NaN: none). */
    private static int assertSearchesFind(final Shapes shapes, final float[] ray, final float t, final double beyond,
            final String what) {
        final Query tree = shapes.query().set(ray[0], ray[1], ray[2], ray[3], ray[4], ray[5]);
        final Query binned = shapes.query().set(ray[0], ray[1], ray[2], ray[3], ray[4], ray[5]);
        final RadialBins eye = shapes.binsAround(ray[0], ray[1], ray[2]);

        assertEquals(!Float.isNaN(t), shapes.nearest(tree, 0, INF), what + ": the tree");
        assertEquals(!Float.isNaN(t), shapes.nearest(binned, 0, INF, eye), what + ": the bins around its origin");
        if (!Float.isNaN(t)) {
            assertEquals(Float.floatToRawIntBits(t), Float.floatToRawIntBits(tree.t()), what + ": the tree's distance");
            assertEquals(Float.floatToRawIntBits(t), Float.floatToRawIntBits(binned.t()), what + ": the bins' distance");
        }
        // A light on the ray beyond the shape: its shadow ray is blocked where the kernel hits.
        final float[] light = new float[3];
        for (int axis = 0; axis < 3; axis++)
            light[axis] = (float) (ray[axis] + beyond * ray[3 + axis]);
        if (!Float.isFinite(light[0] + light[1] + light[2]))
            return 0;
        final float tmax = Math.nextDown((float) Math.sqrt(square(light[0] - ray[0]) + square(light[1] - ray[1])
                + square(light[2] - ray[2])));
        final Query shadow = shapes.query().set(ray[0], ray[1], ray[2], ray[3], ray[4], ray[5]);
        assertEquals(!Float.isNaN(t) && t <= tmax, shapes.any(shadow, 0, tmax, shapes.binsAround(light[0], light[1],
                light[2])), what + ": the bins around a light at " + Arrays.toString(light));
        return Float.isNaN(t) ? 0 : 1;
    }

    private static double square(final double x) {
        return x * x;
    }

    @Test
    void nearest_raysGrazingASphere_findWhatItsKernelFinds() {
        int hits = 0;
        for (final GrazingRays.Sphere s : GrazingRays.spheres(31, 12_000)) {
            final ShapesBuilder b = new ShapesBuilder();
            b.source();
            b.sphere(s.cx(), s.cy(), s.cz(), s.r());
            final float[] ray = s.ray();
            final double beyond = 2 * (Math.sqrt(square(s.cx() - (double) ray[0]) + square(s.cy() - (double) ray[1])
                    + square(s.cz() - (double) ray[2])) + s.r());

            hits += assertSearchesFind(b.build(), ray, s.kernelDistance(), beyond, s.toString());
        }
        assertTrue(hits > 900, hits + " hits");
    }

    @Test
    void nearest_raysGrazingATriangle_findWhatItsKernelFinds() {
        int hits = 0;
        for (final GrazingRays.Triangle tri : GrazingRays.triangles(32, 12_000)) {
            final float[] v = tri.vertices(), ray = tri.ray();
            final ShapesBuilder b = new ShapesBuilder();
            b.source();
            b.triangle(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
            double beyond = 0;
            for (int i = 0; i < 9; i += 3)
                beyond = Math.max(beyond, 2 * Math.sqrt(square(v[i] - (double) ray[0]) + square(v[i + 1] - (double) ray[1])
                        + square(v[i + 2] - (double) ray[2])));

            hits += assertSearchesFind(b.build(), ray, tri.kernelDistance(), beyond, tri.toString());
        }
        assertTrue(hits > 900, hits + " hits");
    }
}
