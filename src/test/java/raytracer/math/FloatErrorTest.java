package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class FloatErrorTest {

    @Test
    void gamma_smallN_isAboutNUlps() {
        assertEquals(3 * 0x1p-24, FloatError.gamma(3), 1e-12);
    }

    @Test
    void offsetOrigin_towardsNormal_movesAlongNormal() {
        final Point p = new Point(100, 0.5f, -3);

        final Point q = FloatError.offsetOrigin(p, Vec3.Y, Vec3.Y);

        assertTrue(q.y() > p.y());
        assertEquals(p.x(), q.x());
        assertEquals(p.z(), q.z());
    }

    @Test
    void offsetOrigin_againstNormal_movesToTheOtherSide() {
        final Point p = new Point(-7, -2, 0);

        final Point q = FloatError.offsetOrigin(p, Vec3.Y, new Vec3(0.6f, -0.8f, 0));

        assertTrue(q.y() < p.y());
    }

    @Test
    void offsetOrigin_largeCoordinates_movesByUlpsNotAConstant() {
        final float big = 1e4f;

        final float moved = FloatError.offsetOrigin(new Point(0, big, 0), Vec3.Y, Vec3.Y).y() - big;

        assertTrue(moved >= 100 * Math.ulp(big), "moved " + moved);
        assertTrue(moved <= 1e-4f * big, "moved " + moved);
    }

    @Test
    void offsetOrigin_nearZero_movesByAFixedAmount() {
        final Point q = FloatError.offsetOrigin(Point.ORIGIN, Vec3.Y, Vec3.Y);

        assertTrue(q.y() > 0 && q.y() < 1e-3f);
    }
}
