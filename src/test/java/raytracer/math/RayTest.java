package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class RayTest {

    @Test
    void invDir_isComponentWiseInverse() {
        final Ray r = new Ray(Point.ORIGIN, new Vec3(0.5f, -0.25f, 0));

        assertEquals(2, r.invDir().x());
        assertEquals(-4, r.invDir().y());
        assertEquals(Float.POSITIVE_INFINITY, r.invDir().z());
    }

    @Test
    void eval_distance_isBasePlusTDir() {
        final Ray r = new Ray(new Point(1, 2, 3), Vec3.Z);

        assertEquals(new Point(1, 2, 8), r.eval(5));
    }

    @Test
    void reflect_atPoint_mirrorsDirection() {
        final Ray r = new Ray(Point.ORIGIN, new Vec3(1, -1, 0).normalized()).reflect(new Point(1, 0, 0), Vec3.Y);

        assertEquals(new Point(1, 0, 0), r.base());
        assertEquals(new Vec3(1, 1, 0).normalized(), r.dir());
    }

    @Test
    void equals_sameBaseAndDir_isEqualWithSameHash() {
        final Ray a = new Ray(new Point(1, 2, 3), Vec3.X), b = new Ray(new Point(1, 2, 3), Vec3.X);

        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
    }
}
