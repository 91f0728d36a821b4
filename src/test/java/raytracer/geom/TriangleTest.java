package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.def.StandardObj;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

class TriangleTest {

    private static final float INF = Float.POSITIVE_INFINITY;
    /** In the plane z = 2: a at the origin's projection, b along x, c along y. */
    private final Triangle tri = new Triangle(new Point(0, 0, 2), new Point(4, 0, 2), new Point(0, 4, 2));
    private final Obj obj = new StandardObj(tri, new SingleColor(Color.RED));

    private static Ray alongZ(final float x, final float y) {
        return new Ray(new Point(x, y, 0), Vec3.Z);
    }

    @Test
    void hit_rayThroughInterior_hitsAtDistance() {
        final Hit h = tri.hit(alongZ(1, 1), obj, 0, INF);

        assertTrue(h.hits());
        assertEquals(2, h.getParameter(), 1e-6);
        assertEquals(new Point(1, 1, 2), h.getPoint());
        assertSame(obj, h.get());
    }

    @Test
    void hit_normal_isCMinusACrossBMinusA() {
        final Hit h = tri.hit(alongZ(1, 1), obj, 0, INF);

        assertEquals(new Vec3(0, 0, -1), h.getNormal());
    }

    @Test
    void hit_uv_isBarycentricWeightsOfBAndC() {
        final Hit h = tri.hit(alongZ(1, 2), obj, 0, INF);

        assertEquals(new Vec2(0.25f, 0.5f), h.getUV());
    }

    @Test
    void hit_rayOutside_misses() {
        assertFalse(tri.hit(alongZ(3, 3), obj, 0, INF).hits());
        assertFalse(tri.hit(alongZ(-0.1f, 1), obj, 0, INF).hits());
    }

    @Test
    void hit_triangleBehindOrigin_misses() {
        final Ray away = new Ray(new Point(1, 1, 3), Vec3.Z);

        assertFalse(tri.hit(away, obj, 0, INF).hits());
    }

    @Test
    void hit_distanceOutsideInterval_misses() {
        assertFalse(tri.hit(alongZ(1, 1), obj, 0, 1.9f).hits());
        assertFalse(tri.hit(alongZ(1, 1), obj, 2.1f, INF).hits());
        assertTrue(tri.hit(alongZ(1, 1), obj, 1.9f, 2.1f).hits());
    }

    @Test
    void hit_intervalIsOnDistanceNotBarycentric() {
        // The course's framework compared a barycentric weight with [tmin, tmax]; t = 2, weight 0.75.
        final Hit h = tri.hit(alongZ(0.5f, 3), obj, 0, 1);

        assertFalse(h.hits());
    }

    @Test
    void hit_parallelRay_misses() {
        final Ray parallel = new Ray(new Point(-1, 1, 2), Vec3.X);

        assertFalse(tri.hit(parallel, obj, 0, INF).hits());
    }

    @Test
    void hit_fromBehind_hitsWithSameNormal() {
        final Hit h = tri.hit(new Ray(new Point(1, 1, 5), new Vec3(0, 0, -1)), obj, 0, INF);

        assertTrue(h.hits());
        assertEquals(3, h.getParameter(), 1e-6);
        assertEquals(new Vec3(0, 0, -1), h.getNormal());
    }

    @Test
    void hit_throughVertexAndEdge_hits() {
        assertTrue(tri.hit(alongZ(0, 0), obj, 0, INF).hits());
        assertTrue(tri.hit(alongZ(2, 2), obj, 0, INF).hits());
    }

    @Test
    void bbox_spansTheVertices() {
        assertEquals(BBox.create(new Point(0, 0, 2), new Point(4, 4, 2)), tri.bbox());
    }

    @Test
    void equalsHashCode_sameVertices_equal() {
        final Triangle same = new Triangle(new Point(0, 0, 2), new Point(4, 0, 2), new Point(0, 4, 2));

        assertEquals(tri, same);
        assertEquals(tri.hashCode(), same.hashCode());
    }

    @Test
    void equals_otherVertexOrder_notEqual() {
        assertNotEquals(tri, new Triangle(new Point(4, 0, 2), new Point(0, 0, 2), new Point(0, 4, 2)));
    }
}
