package raytracer.core.def;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.math.Color;
import raytracer.math.Point;

@Tag("project")
class PointLightSourceTest {

    @Test
    void getters_returnLocationAndColour() {
        final PointLightSource l = new PointLightSource(new Point(1, 2, 3), Color.CYAN);

        assertEquals(new Point(1, 2, 3), l.getLocation());
        assertEquals(Color.CYAN, l.getColor());
    }

    @Test
    void equals_isIdentity_asTheCourses() {
        final PointLightSource a = new PointLightSource(new Point(1, 2, 3), Color.CYAN);

        assertEquals(a, a);
        assertNotEquals(a, new PointLightSource(new Point(1, 2, 3), Color.CYAN));
    }

    @Test
    void hashCode_combinesIdentityLocationAndColour() {
        final PointLightSource a = new PointLightSource(new Point(1, 2, 3), Color.CYAN);

        assertEquals(System.identityHashCode(a) ^ new Point(1, 2, 3).hashCode() ^ Color.CYAN.hashCode(), a.hashCode());
    }

    @Test
    void constructor_null_isAcceptedAsInTheCourse() {
        assertNull(new PointLightSource(null, Color.RED).getLocation());
    }
}
