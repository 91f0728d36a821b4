package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.math.Point;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

@Tag("project")
class UtilTest {

    @Test
    void computePlaneUV_floor_isMinusZMinusX() {
        assertEquals(new Vec2(-3, -2), Util.computePlaneUV(Vec3.Y, Point.ORIGIN, new Point(2, 0, 3)));
    }

    @Test
    void computePlaneUV_relativeToSupport() {
        assertEquals(new Vec2(0, 0), Util.computePlaneUV(Vec3.Y, new Point(5, 0, 5), new Point(5, 0, 5)));
    }

    @Test
    void computeSphereUV_poles_andEquator() {
        assertEquals(new Vec2(0, 1), Util.computeSphereUV(Vec3.Z));
        assertEquals(new Vec2(0.5f, 1), Util.computeSphereUV(new Vec3(0, 0, -1)));
        assertEquals(new Vec2(0.25f, 0.5f), Util.computeSphereUV(Vec3.Y));
    }
}
