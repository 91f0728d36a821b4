package raytracer.core.def;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Obj;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec2;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class LazyHitTestTest {

    private static final class Counting extends LazyHitTest {
        int calculations;

        Counting(final Obj obj) {
            super(obj);
        }

        @Override
        protected boolean calculateHit() {
            calculations++;
            return true;
        }

        @Override
        public float getParameter() {
            return 1;
        }

        @Override
        public Point getPoint() {
            return Point.ORIGIN;
        }

        @Override
        public Vec3 getNormal() {
            return Vec3.Y;
        }

        @Override
        public Vec2 getUV() {
            return new Vec2(0, 0);
        }
    }

    @Test
    void hits_askedTwice_calculatesOnce() {
        final Counting hit = new Counting(null);

        assertTrue(hit.hits());
        assertTrue(hit.hits());

        assertEquals(1, hit.calculations);
    }

    @Test
    void get_returnsTheConstructorsObject() {
        final Obj obj = new StandardObj(GeomFactory.createSphere(Point.ORIGIN, 1), new SingleColor(Color.RED));

        assertSame(obj, new Counting(obj).get());
    }
}
