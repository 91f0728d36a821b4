package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

@Tag("project")
class BBoxedPrimitiveTest {

    /** Counts how often its own test runs; always hits. */
    private static final class Counting extends BBoxedPrimitive {
        int tests;

        Counting(final BBox box) {
            super(box);
        }

        Counting() {
        }

        void resize(final BBox box) {
            setBBox(box);
        }

        @Override
        public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
            tests++;
            return Hit.Yes.get();
        }
    }

    @Test
    void hit_boxMissed_skipsHitTest() {
        final Counting p = new Counting(BBox.create(new Point(5, 5, 5), new Point(6, 6, 6)));

        assertFalse(p.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, Float.POSITIVE_INFINITY).hits());
        assertEquals(0, p.tests);
    }

    @Test
    void hit_boxHit_runsHitTest() {
        final Counting p = new Counting(BBox.create(new Point(-1, -1, 5), new Point(1, 1, 6)));

        assertTrue(p.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, Float.POSITIVE_INFINITY).hits());
        assertEquals(1, p.tests);
    }

    @Test
    void defaultConstructor_hasInfiniteBox_andSetBBoxReplacesIt() {
        final Counting p = new Counting();
        assertSame(BBox.INF, p.bbox());

        final BBox box = BBox.create(Point.ORIGIN, new Point(1, 1, 1));
        p.resize(box);

        assertEquals(box, p.bbox());
    }
}
