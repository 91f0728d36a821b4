package raytracer.kernel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class SphereKernelTest {

    @Test
    void intersect_farAway_keepsRelativeAccuracy() {
        // A unit sphere 10^5 radii away, the ray aimed half a radius from its centre.
        final float d = 1e5f;

        final float t = SphereKernel.intersect(0.5f, 0, -d, 0, 0, 1, 0, 0, 0, 1, 0, Float.POSITIVE_INFINITY);

        final double exact = d - Math.sqrt(0.75);
        assertEquals(exact, t, exact * 1e-6);
    }

    @Test
    void intersect_grazingMiss_isNaN() {
        assertTrue(Float.isNaN(SphereKernel.intersect(1.5f, 0, -1e5f, 0, 0, 1, 0, 0, 0, 1, 0, Float.POSITIVE_INFINITY)));
    }

    @Test
    void intersect_rayOnlyTouchingTheSphere_misses() {
        assertTrue(Float.isNaN(SphereKernel.intersect(1, 0, -10, 0, 0, 1, 0, 0, 0, 1, 0, Float.POSITIVE_INFINITY)));
    }

    @Test
    void intersect_rayAHairOutsideWhereItsOffsetRoundsAway_misses() {
        // Centre −1, radius 1: the sphere ends at x = 0, and the ray runs at x = 10⁻⁴⁰, where o − c rounds to 1.
        assertTrue(Float.isNaN(SphereKernel.intersect(1e-40f, 0, -10, 0, 0, 1, -1, 0, 0, 1, 0, Float.POSITIVE_INFINITY)));
    }
}
