package raytracer.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

@Tag("project")
class PerspectiveCameraTest {

    private final Camera cam = new PerspectiveCamera(new Point(0, 4, -10), Point.ORIGIN, new Vec3(0, 5, 0), 3, 4, 3);

    @Test
    void cast_centre_looksAtTheTarget() {
        final Ray r = cam.cast(0.5f, 0.5f);

        assertEquals(new Point(0, 4, -10), r.base());
        assertEquals(Point.ORIGIN.sub(new Point(0, 4, -10)).normalized(), r.dir());
    }

    @Test
    void cast_topLeft_isLeftAndUp() {
        final Ray centre = cam.cast(0.5f, 0.5f), topLeft = cam.cast(0, 0);

        assertTrue(topLeft.dir().x() < centre.dir().x());
        assertTrue(topLeft.dir().y() > centre.dir().y());
        assertEquals(1, topLeft.dir().norm(), 1e-6);
    }

    @Test
    void cast_corner_throughImagePlaneCorner() {
        final Camera straight = new PerspectiveCamera(Point.ORIGIN, Vec3.Z, Vec3.Y, 3, 4, 3);

        assertEquals(new Vec3(-2, 1.5f, 3).normalized(), straight.cast(0, 0).dir());
        assertEquals(new Vec3(2, -1.5f, 3).normalized(), straight.cast(1, 1).dir());
    }

    @Test
    void constructors_lookAtAndGaze_agree() {
        final Camera gaze = new PerspectiveCamera(new Point(0, 4, -10), new Vec3(0, -4, 10), new Vec3(0, 5, 0), 3, 4, 3);

        assertEquals(cam.cast(0.2f, 0.7f), gaze.cast(0.2f, 0.7f));
    }
}
