package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class PointTest {

    @Test
    void subPoint_isVectorFromArgumentToThis() {
        final Vec3 v = new Point(4, 5, 6).sub(new Point(1, 1, 1));

        assertEquals(new Vec3(3, 4, 5), v);
        assertEquals(0, v.w());
    }

    @Test
    void addSubVec3_movesThePoint() {
        final Point p = new Point(1, 2, 3);

        assertEquals(new Point(2, 2, 3), p.add(Vec3.X));
        assertEquals(new Point(1, 1, 3), p.sub(Vec3.Y));
        assertEquals(1, p.add(Vec3.X).w());
    }
}
