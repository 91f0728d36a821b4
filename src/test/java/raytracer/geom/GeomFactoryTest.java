package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

import raytracer.math.Point;
import raytracer.math.Vec3;

@Tag("project")
class GeomFactoryTest {

    private static final Point A = new Point(0, 0, 0), B = new Point(1, 0, 0), C = new Point(0, 1, 0);
    private static final Point NAN = new Point(Float.NaN, 0, 0);

    private static void assertRejected(final String expected, final Executable call) {
        final IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call);
        assertTrue(e.getMessage().contains(expected), e.getMessage());
    }

    @Test
    void createPlane_collinearPoints_throws() {
        assertRejected("collinear", () -> GeomFactory.createPlane(A, B, new Point(2, 0, 0)));
    }

    @Test
    void createPlane_nullOrNanPoint_throwsNamingIt() {
        assertRejected("null", () -> GeomFactory.createPlane(A, null, C));
        assertRejected("not finite", () -> GeomFactory.createPlane(A, B, NAN));
    }

    @Test
    void createPlane_zeroOrInvalidNormal_throws() {
        assertRejected("zero", () -> GeomFactory.createPlane(Vec3.ZERO, A));
        assertRejected("not finite", () -> GeomFactory.createPlane(Vec3.INF, A));
        assertRejected("null", () -> GeomFactory.createPlane((Vec3) null, A));
        assertRejected("null", () -> GeomFactory.createPlane(Vec3.Y, null));
    }

    @Test
    void createSphere_badRadius_throws() {
        assertRejected("not positive", () -> GeomFactory.createSphere(A, 0));
        assertRejected("not positive", () -> GeomFactory.createSphere(A, -1));
        assertRejected("not a finite", () -> GeomFactory.createSphere(A, Float.NaN));
        assertRejected("not a finite", () -> GeomFactory.createSphere(A, Float.POSITIVE_INFINITY));
    }

    @Test
    void createSphere_badCentre_throws() {
        assertRejected("null", () -> GeomFactory.createSphere(null, 1));
        assertRejected("not finite", () -> GeomFactory.createSphere(NAN, 1));
    }

    @Test
    void createTriangle_badVertex_throws() {
        assertRejected("null", () -> GeomFactory.createTriangle(A, B, null));
        assertRejected("not finite", () -> GeomFactory.createTriangle(NAN, B, C));
    }
}
