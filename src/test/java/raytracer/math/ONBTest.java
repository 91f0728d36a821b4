package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.Bits;

@Tag("project")
class ONBTest {

    private static void assertOrthonormal(final ONB b) {
        assertEquals(1, b.u().norm(), 1e-6);
        assertEquals(1, b.v().norm(), 1e-6);
        assertEquals(1, b.w().norm(), 1e-6);
        assertOrthogonal(b);
    }

    private static void assertOrthogonal(final ONB b) {
        assertEquals(0, b.u().dot(b.v()), 1e-6);
        assertEquals(0, b.v().dot(b.w()), 1e-6);
        assertEquals(0, b.w().dot(b.u()), 1e-6);
    }

    @Test
    void fromW_y_usesWCrossX() {
        final ONB b = ONB.fromW(Vec3.Y);

        assertEquals(new Vec3(0, 0, -1), b.u());
        assertEquals(new Vec3(-1, 0, 0), b.v());
        assertEquals(Vec3.Y, b.w());
    }

    @Test
    void fromW_nearlyX_fallsBackToY() {
        final Vec3 w = new Vec3(1, 0.01f, 0).normalized();
        final ONB b = ONB.fromW(new Vec3(1, 0.01f, 0));

        assertOrthogonal(b);
        assertEquals(w, b.w());
        assertEquals(w.cross(Vec3.Y), b.u());
    }

    @Test
    void fromW_tilted_leavesUAsWCrossXUnnormalised_asTheCourse() {
        final Vec3 w = new Vec3(0.3f, 2, -1).normalized();
        final ONB b = ONB.fromW(new Vec3(0.3f, 2, -1));

        assertOrthogonal(b);
        Bits.assertBitsEqual(w.cross(Vec3.X), b.u(), "u");
        Bits.assertBitsEqual(w.cross(w.cross(Vec3.X)), b.v(), "v");
        // |w × X| = sqrt(1 − w_x²) for a unit w: shorter than 1 wherever w leans towards X.
        assertEquals(Math.sqrt(1 - w.x() * w.x()), b.u().norm(), 1e-6);
    }

    @Test
    void fromUAndFromV_leaveTheSecondAxisUnnormalised_asTheCourse() {
        final Vec3 a = new Vec3(1, 2, 3).normalized();

        Bits.assertBitsEqual(a.cross(Vec3.X), ONB.fromU(new Vec3(1, 2, 3)).v(), "fromU's v");
        Bits.assertBitsEqual(a.cross(Vec3.X), ONB.fromV(new Vec3(1, 2, 3)).u(), "fromV's u");
    }

    @Test
    void fromWV_cameraAxes_rightAndDown() {
        final ONB b = ONB.fromWV(new Vec3(0, 0, -1), new Vec3(0, -1, 0));

        assertEquals(Vec3.X, b.u());
        assertEquals(new Vec3(0, -1, 0), b.v());
        assertOrthonormal(b);
    }

    @Test
    void everyFactory_keepsItsFirstAxisAndIsOrthonormal() {
        final Vec3 a = new Vec3(1, 2, 3), c = new Vec3(-2, 0.5f, 1);

        assertEquals(a.normalized(), ONB.fromU(a).u());
        assertEquals(a.normalized(), ONB.fromV(a).v());
        assertOrthogonal(ONB.fromU(a));
        assertOrthogonal(ONB.fromV(a));
        assertEquals(a.normalized(), ONB.fromUV(a, c).u());
        assertEquals(a.normalized(), ONB.fromVU(a, c).v());
        assertEquals(a.normalized(), ONB.fromUW(a, c).u());
        assertEquals(a.normalized(), ONB.fromWU(a, c).w());
        assertEquals(a.normalized(), ONB.fromVW(a, c).v());
        for (final ONB b : new ONB[] { ONB.fromUV(a, c), ONB.fromVU(a, c),
                ONB.fromUW(a, c), ONB.fromWU(a, c), ONB.fromVW(a, c), ONB.fromWV(a, c) })
            assertOrthonormal(b);
    }

    @Test
    void combine_coefficients_weightTheAxes() {
        final ONB b = ONB.fromW(Vec3.Y);

        assertEquals(new Vec3(-2, 3, -1), b.combine(1, 2, 3));
    }
}
