package raytracer.core.def;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

import raytracer.math.Color;
import raytracer.math.Point;

class PointLightSourceTest {

    @Test
    void getters_returnLocationAndColour() {
        final PointLightSource l = new PointLightSource(new Point(1, 2, 3), Color.CYAN);

        assertEquals(new Point(1, 2, 3), l.getLocation());
        assertEquals(Color.CYAN, l.getColor());
    }

    @Test
    void equalsHashCode_sameData_equal() {
        final PointLightSource a = new PointLightSource(new Point(1, 2, 3), Color.CYAN);
        final PointLightSource b = new PointLightSource(new Point(1, 2, 3), Color.CYAN);

        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
        assertNotEquals(a, new PointLightSource(new Point(1, 2, 3), Color.RED));
    }

    @Test
    void constructor_null_throws() {
        assertThrows(IllegalArgumentException.class, () -> new PointLightSource(null, Color.RED));
    }
}
