package raytracer.core.def;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Hit;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class StandardObjTest {

    private final Primitive sphere = GeomFactory.createSphere(new Point(0, 0, 5), 1);

    @Test
    void hit_reportsItselfWhateverObjIsPassed() {
        final StandardObj obj = new StandardObj(sphere, new SingleColor(Color.RED));

        final Hit h = obj.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, Float.POSITIVE_INFINITY);

        assertSame(obj, h.get());
    }

    @Test
    void shade_usesItsShader() {
        final StandardObj obj = new StandardObj(sphere, new SingleColor(Color.RED));

        assertEquals(Color.RED, obj.shade(null, null));
    }

    @Test
    void bbox_isThePrimitivesBox() {
        assertEquals(sphere.bbox(), new StandardObj(sphere, new SingleColor(Color.RED)).bbox());
    }

    @Test
    void equalsHashCode_byPrimitiveOnly() {
        final StandardObj red = new StandardObj(sphere, new SingleColor(Color.RED));
        final StandardObj blue = new StandardObj(GeomFactory.createSphere(new Point(0, 0, 5), 1), new SingleColor(Color.BLUE));

        assertEquals(red, blue);
        assertEquals(red.hashCode(), blue.hashCode());
        assertNotEquals(red, new StandardObj(GeomFactory.createSphere(new Point(0, 0, 6), 1), new SingleColor(Color.RED)));
    }

    @Test
    void constructor_nullShader_isAcceptedAsInTheCourse_forTestsOfHits() {
        final StandardObj o = new StandardObj(sphere, null);

        assertTrue(o.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, Float.POSITIVE_INFINITY).hits());
        assertThrows(NullPointerException.class, () -> o.shade(Hit.Yes.get(), null));
    }

    @Test
    void constructor_nullPrimitive_isAccepted_andItsBoxThenFails() {
        assertThrows(NullPointerException.class, () -> new StandardObj(null, new SingleColor(Color.RED)).bbox());
    }
}
