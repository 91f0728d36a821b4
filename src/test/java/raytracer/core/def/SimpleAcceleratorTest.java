package raytracer.core.def;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.Trace;
import raytracer.geom.BBox;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class SimpleAcceleratorTest {

    private static Obj sphereAt(final float z) {
        return new StandardObj(GeomFactory.createSphere(new Point(0, 0, z), 1), new SingleColor(Color.WHITE));
    }

    @Test
    void hit_severalInLine_returnsTheNearest() {
        final SimpleAccelerator accel = new SimpleAccelerator();
        final Obj far = sphereAt(20), near = sphereAt(5), middle = sphereAt(10);
        accel.add(far);
        accel.add(near);
        accel.add(middle);

        final Hit h = accel.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, Float.POSITIVE_INFINITY);

        assertSame(near, h.get());
        assertEquals(4, h.getParameter(), 1e-6);
    }

    @Test
    void hit_nearerTriangleWithWeightAboveTheFoundDistance_isFound() {
        // After the far triangle (distance 0.5) tmax is 0.5; the near one's weight of c is 0.75.
        // The course's triangle compared that weight with tmax and was lost; the search here asks
        // for distances.
        final SimpleAccelerator accel = new SimpleAccelerator();
        final Obj far = triangleAt(0.5f), near = triangleAt(0.25f);
        accel.add(far);
        accel.add(near);

        final Hit h = accel.hit(new Ray(new Point(0.5f, 3, 0), Vec3.Z), null, 0, Float.POSITIVE_INFINITY);

        assertSame(near, h.get());
        assertEquals(0.25f, h.getParameter(), 1e-6);
    }

    private static Obj triangleAt(final float z) {
        return new StandardObj(GeomFactory.createTriangle(new Point(0, 0, z), new Point(4, 0, z), new Point(0, 4, z)),
                new SingleColor(Color.WHITE));
    }

    @Test
    void hit_objectAnsweringNull_failsNamingItsClass() {
        // The course's search fails too, with a NullPointerException; this one says what went wrong.
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(new NullHit());

        final NullPointerException e = assertThrows(NullPointerException.class,
                () -> accel.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, Float.POSITIVE_INFINITY));

        assertEquals(NullHit.class.getName() + ".hit returned null instead of a Hit: a miss is Hit.No.get()",
                e.getMessage());
    }

    /** An object as a student's BVH may be written: null for a miss. */
    private static final class NullHit implements Obj {
        @Override
        public BBox bbox() {
            return BBox.INF;
        }

        @Override
        public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
            return null;
        }

        @Override
        public Color shade(final Hit hit, final Trace trace) {
            return Color.BLACK;
        }
    }

    @Test
    void hit_nothingInRange_misses() {
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(sphereAt(20));

        assertFalse(accel.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, 10).hits());
    }

    @Test
    void bbox_isInfinite() {
        assertSame(BBox.INF, new SimpleAccelerator().bbox());
    }

    @Test
    void shade_accelerator_throwsIllegalState() {
        assertThrows(IllegalStateException.class, () -> new SimpleAccelerator().shade(Hit.Yes.get(), null));
    }

    @Test
    void add_null_isAcceptedAsInTheCourse_andTheSearchThenFails() {
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(null);

        assertThrows(NullPointerException.class, () -> accel.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, 10));
    }
}
