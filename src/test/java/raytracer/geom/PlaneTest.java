package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.Bits;
import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.def.StandardObj;
import raytracer.math.Color;
import raytracer.math.Constants;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class PlaneTest {

    private static final float INF = Float.POSITIVE_INFINITY;

    private static Hit hit(final Primitive p, final Ray r, final float tmin, final float tmax) {
        final Obj obj = new StandardObj(p, new SingleColor(Color.GRAY));
        return p.hit(r, obj, tmin, tmax);
    }

    @Test
    void hit_orthogonalRay_hitsWithPlaneNormal() {
        final Primitive plane = GeomFactory.createPlane(new Vec3(0, 0, 1), new Point(0, 0, 1));

        final Hit h = hit(plane, new Ray(Point.ORIGIN, Vec3.Z), 0, INF);

        assertTrue(h.hits());
        assertEquals(1, h.getParameter(), 1e-6);
        assertEquals(new Vec3(0, 0, 1), h.getNormal());
    }

    @Test
    void hit_rayParallelToPlane_misses() {
        final Primitive plane = GeomFactory.createPlane(new Vec3(1, 0, 0), Point.ORIGIN);

        assertFalse(hit(plane, new Ray(Point.ORIGIN, Vec3.Z), 0, INF).hits());
    }

    @Test
    void hit_fromBelow_normalIsNotFlipped() {
        final Primitive plane = GeomFactory.createPlane(Vec3.Y, Point.ORIGIN);

        final Hit h = hit(plane, new Ray(new Point(0, -2, 0), Vec3.Y), 0, INF);

        assertEquals(2, h.getParameter(), 1e-6);
        assertEquals(Vec3.Y, h.getNormal());
    }

    @Test
    void hit_outsideInterval_misses() {
        final Primitive plane = GeomFactory.createPlane(Vec3.Y, Point.ORIGIN);
        final Ray down = new Ray(new Point(0, 3, 0), new Vec3(0, -1, 0));

        assertFalse(hit(plane, down, 0, 2.9f).hits());
        assertFalse(hit(plane, down, 3.1f, INF).hits());
        assertFalse(hit(plane, new Ray(new Point(0, 3, 0), Vec3.Y), 0, INF).hits());
    }

    @Test
    void hit_pointAndUV_followComputePlaneUV() {
        final Primitive plane = GeomFactory.createPlane(Vec3.Y, new Point(1, 0, 1));

        final Hit h = hit(plane, new Ray(new Point(3, 5, -2), new Vec3(0, -1, 0)), 0, INF);

        assertEquals(new Point(3, 0, -2), h.getSurfacePoint());
        assertEquals(Util.computePlaneUV(Vec3.Y, new Point(1, 0, 1), new Point(3, 0, -2)), h.getUV());
    }

    @Test
    void getPoint_isLiftedAlongTheNormal_asTheCoursesSkeleton() {
        final Primitive plane = GeomFactory.createPlane(Vec3.Y, new Point(1, 0, 1));
        final Ray down = new Ray(new Point(3, 5, -2), new Vec3(0, -1, 0));

        final Hit h = hit(plane, down, 0, INF);

        Bits.assertBitsEqual(down.eval(h.getParameter()).add(Vec3.Y.scale(0.0001f)), h.getPoint(), "point");
    }

    @Test
    void hit_nearerThanEps_misses() {
        final Primitive plane = GeomFactory.createPlane(Vec3.Y, Point.ORIGIN);

        assertFalse(hit(plane, new Ray(new Point(0, Constants.EPS / 2, 0), new Vec3(0, -1, 0)), 0, INF).hits());
        assertTrue(hit(plane, new Ray(new Point(0, 2 * Constants.EPS, 0), new Vec3(0, -1, 0)), 0, INF).hits());
    }

    @Test
    void bbox_isInfinite() {
        assertSame(BBox.INF, GeomFactory.createPlane(Vec3.Y, Point.ORIGIN).bbox());
    }

    @Test
    void createPlaneThreePoints_normalIsBMinusACrossCMinusA() {
        final Primitive plane = GeomFactory.createPlane(Point.ORIGIN, new Point(0, 0, 1), new Point(1, 0, 0));

        final Hit h = hit(plane, new Ray(new Point(0.2f, 1, 0.2f), new Vec3(0, -1, 0)), 0, INF);

        assertEquals(Vec3.Y, h.getNormal());
    }

    @Test
    void equalsHashCode_threePointsAndNormalForm_agree() {
        final Primitive a = GeomFactory.createPlane(new Point(0, 2, 0), new Point(0, 2, 1), new Point(1, 2, 0));
        final Primitive b = GeomFactory.createPlane(new Vec3(0, 5, 0), new Point(7, 2, -3));

        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
    }

    @Test
    void equalsHashCode_sameData_sameHash() {
        final Primitive a = GeomFactory.createPlane(new Vec3(42, 43, 100), new Point(-4, 3, -312.2f));
        final Primitive b = GeomFactory.createPlane(new Vec3(42, 43, 100), new Point(-4, 3, -312.2f));

        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
    }

    @Test
    void equals_oppositeNormal_notEqual() {
        assertFalse(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN).equals(GeomFactory.createPlane(new Vec3(0, -1, 0),
                Point.ORIGIN)));
    }
}
