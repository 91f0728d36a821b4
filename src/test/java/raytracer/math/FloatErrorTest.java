package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class FloatErrorTest {

    @Test
    void gamma_smallN_isAboutNUlps() {
        assertEquals(3 * 0x1p-24, FloatError.gamma(3), 1e-12);
    }

    @Test
    void offsetOrigin_towardsNormal_movesPastTheErrorBound() {
        final Point p = new Point(100, 0.5f, -3);
        final Vec3 error = new Vec3(1e-3f, 2e-3f, 1e-3f);

        final Point q = FloatError.offsetOrigin(p, error, Vec3.Y, Vec3.Y);

        assertTrue(q.y() > p.y() + error.y(), "moved to " + q.y());
        assertEquals(p.x(), q.x());
        assertEquals(p.z(), q.z());
    }

    @Test
    void offsetOrigin_againstNormal_movesToTheOtherSide() {
        final Point p = new Point(-7, -2, 0);

        final Point q = FloatError.offsetOrigin(p, new Vec3(1e-6f, 1e-6f, 1e-6f), Vec3.Y, new Vec3(0.6f, -0.8f, 0));

        assertTrue(q.y() < p.y() - 1e-6f);
    }

    @Test
    void offsetOrigin_tiltedNormal_usesTheErrorAlongTheNormal() {
        final Vec3 n = new Vec3(1, 1, 0).normalized();
        final Point p = new Point(10, 10, 10);
        final Vec3 error = new Vec3(1e-4f, 1e-4f, 1e-4f);

        final Point q = FloatError.offsetOrigin(p, error, n, n);

        // Moved along n by |n|·error = √2·1e-4, at least.
        assertTrue(q.sub(p).dot(n) >= Math.sqrt(2) * 1e-4f, "moved " + q.sub(p));
    }

    @Test
    void offsetOrigin_zeroError_stillMovesOneUlp() {
        final Point q = FloatError.offsetOrigin(new Point(0, 1, 0), Vec3.ZERO, Vec3.Y, Vec3.Y);

        assertEquals(Math.nextUp(1f), q.y());
    }

    @Test
    void roundedFromDouble_coversHalfAnUlp() {
        final Vec3 e = FloatError.roundedFromDouble(new Point(1e4f, 0, -3), 1e4, 0, 3);

        assertTrue(e.x() >= Math.ulp(1e4f) / 2);
        assertTrue(e.y() > 0);
        assertTrue(e.z() >= Math.ulp(3f) / 2);
    }

    @Test
    void assumedError_growsWithTheCoordinates() {
        final Vec3 e = FloatError.assumedError(new Point(1e4f, 1, 0));

        assertTrue(e.x() > 100 * Math.ulp(1e4f));
        assertTrue(e.y() > 100 * Math.ulp(1f) && e.y() < 1e-4f);
        assertTrue(e.z() > 0);
    }
}
