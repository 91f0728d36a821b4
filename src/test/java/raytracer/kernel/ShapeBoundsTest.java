package raytracer.kernel;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.math.FloatError;

/**
 * A shape's box holds every point at which its kernel reports a hit: a ray that grazes the shape
 * ({@link GrazingRays}) and that the kernel hits passes the box test, up to the hit's own distance
 * (the tie a search must still find).
 */
@Tag("project")
class ShapeBoundsTest {

    private static final float INF = Float.POSITIVE_INFINITY, FROM = FloatError.MIN_HIT_DISTANCE;

    /** Whether the box test passes the ray between FROM and tmax. */
    private static boolean boxHit(final float[] box, final float[] ray, final float tmax) {
        final float ix = 1 / ray[3], iy = 1 / ray[4], iz = 1 / ray[5];
        return BoxKernel.hits(box, 0, ix < 0 ? 3 : 0, iy < 0 ? 4 : 1, iz < 0 ? 5 : 2, ray[0], ray[1], ray[2], ix, iy, iz,
                FROM, tmax);
    }

    @Test
    void sphere_grazingRaysItsKernelHits_passTheBoxUpToTheHit() {
        final float[] box = new float[6];
        int hits = 0, capHits = 0;
        for (final GrazingRays.Sphere s : GrazingRays.spheres(28, 200_000)) {
            ShapeBounds.sphere(s.cx(), s.cy(), s.cz(), s.r(), box, 0);

            final float t = s.kernelDistance();

            if (Float.isNaN(t))
                continue;
            hits++;
            if (!boxHit(roundedToNearest(s), s.ray(), t))
                capHits++;
            assertTrue(boxHit(box, s.ray(), t), () -> s + ": hit at " + t + " outside its box");
        }
        assertTrue(hits > 15_000, hits + " hits");
        // The rays find what a box of c ± r rounded to nearest would lose.
        assertTrue(capHits > 100, capHits + " hits outside the box rounded to nearest");
    }

    /** c ± r per axis rounded to the nearest float: the box that loses caps of the sphere. */
    private static float[] roundedToNearest(final GrazingRays.Sphere s) {
        return new float[] { s.cx() - s.r(), s.cy() - s.r(), s.cz() - s.r(), s.cx() + s.r(), s.cy() + s.r(),
                s.cz() + s.r() };
    }

    @Test
    void triangle_grazingRaysItsKernelHits_passTheBoxUpToTheHit() {
        final float[] box = new float[6];
        int hits = 0;
        for (final GrazingRays.Triangle tri : GrazingRays.triangles(29, 200_000)) {
            ShapeBounds.triangle(tri.vertices(), 0, box, 0);

            final float t = tri.kernelDistance();

            if (Float.isNaN(t))
                continue;
            hits++;
            assertTrue(boxHit(box, tri.ray(), t), () -> tri + ": hit at " + t + " outside its box");
        }
        assertTrue(hits > 15_000, hits + " hits");
    }

    /** The tightest float box around c ± r, also where c and r differ so much that c ± r rounds in double. */
    @Test
    void sphere_box_isTheTightestFloatBoxAroundCentrePlusAndMinusRadius() {
        final SplittableRandom r = new SplittableRandom(30);
        final float[] box = new float[6];
        for (int n = 0; n < 20_000; n++) {
            final double scale = Math.pow(10, r.nextInt(-30, 31));
            final float c = (float) (r.nextInt(4) == 0 ? 0
                    : scale * Math.pow(10, r.nextDouble(-1, Math.min(12, 37 - Math.log10(scale)))) * (r.nextBoolean() ? 1 : -1)),
                    radius = (float) (scale * r.nextDouble(0.01, 1));
            ShapeBounds.sphere(c, c, c, radius, box, 0);

            final BigDecimal low = new BigDecimal(c).subtract(new BigDecimal(radius)),
                    high = new BigDecimal(c).add(new BigDecimal(radius));
            final String what = c + " ± " + radius + ": " + box[0] + " … " + box[3];
            assertTrue(new BigDecimal(box[0]).compareTo(low) <= 0 && new BigDecimal(Math.nextUp(box[0])).compareTo(low) > 0, what);
            assertTrue(new BigDecimal(box[3]).compareTo(high) >= 0 && new BigDecimal(Math.nextDown(box[3])).compareTo(high) < 0,
                    what);
        }
    }

    /** Where c ± r is a float, that is the box, the course's to the bit: its tests of BVH splits hold it so. */
    @Test
    void sphere_centrePlusAndMinusRadiusFloats_isTheCoursesBox() {
        final float[] box = new float[6];
        ShapeBounds.sphere(1.5f, 0, -3, 0.5f, box, 0);

        assertArrayEquals(new float[] { 1, -0.5f, -3.5f, 2, 0.5f, -2.5f }, box);
    }

    @Test
    void sphere_nearestFloatInsideTheSphere_givesTheNextFloatOut() {
        final float[] box = new float[6];
        ShapeBounds.sphere(100_000, 0, -3, 0.3f, box, 0);

        assertEquals(Math.nextDown(100_000 - 0.3f), box[0]);
        assertEquals(Math.nextUp(100_000.3f), box[3]);
        assertEquals(Math.nextDown(-3.3f), box[2]);
    }

    @Test
    void triangle_box_isTheVerticesSmallestAndLargestCoordinates() {
        final float[] box = new float[6];
        ShapeBounds.triangle(new float[] { 1, -2, 0f, -3, 5, -0f, 2, 4, 7 }, 0, box, 0);

        assertEquals(-3, box[0]);
        assertEquals(-2, box[1]);
        // Of 0.0 and -0.0 the first vertex's stays, as the course's triangle box keeps it.
        assertEquals(Float.floatToIntBits(0f), Float.floatToIntBits(box[2]));
        assertEquals(2, box[3]);
        assertEquals(5, box[4]);
        assertEquals(7, box[5]);
    }
}
