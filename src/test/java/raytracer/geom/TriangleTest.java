package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.Bits;
import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.def.LazyHitTest;
import raytracer.core.def.StandardObj;
import raytracer.kernel.GrazingRays;
import raytracer.math.Color;
import raytracer.math.Constants;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class TriangleTest {

    private static final float INF = Float.POSITIVE_INFINITY;
    /** In the plane z = 2: a at the origin's projection, b along x, c along y. */
    private final Triangle tri = new Triangle(new Point(0, 0, 2), new Point(4, 0, 2), new Point(0, 4, 2));
    private final Obj obj = new StandardObj(tri, new SingleColor(Color.RED));

    private static Ray alongZ(final float x, final float y) {
        return new Ray(new Point(x, y, 0), Vec3.Z);
    }

    /** The project's searches test its box before its kernel: the box must not lose these hits. */
    @Test
    void hitWithin_raysGrazingItAtAnyScale_hitWhereItsKernelHits() {
        int hits = 0;
        for (final GrazingRays.Triangle g : GrazingRays.triangles(34, 20_000)) {
            final float[] v = g.vertices(), r = g.ray();
            final float t = g.kernelDistance();
            final Triangle tri = new Triangle(new Point(v[0], v[1], v[2]), new Point(v[3], v[4], v[5]),
                    new Point(v[6], v[7], v[8]));

            final Hit h = tri.hitWithin(new Ray(new Point(r[0], r[1], r[2]), new Vec3(r[3], r[4], r[5])), null, 0, INF);

            assertEquals(!Float.isNaN(t), h.hits(), g::toString);
            if (h.hits())
                assertEquals(Float.floatToRawIntBits(t), Float.floatToRawIntBits(h.getParameter()));
            hits += h.hits() ? 1 : 0;
        }
        assertTrue(hits > 1500, hits + " hits");
    }

    @Test
    void hit_rayThroughInterior_hitsAtDistance() {
        final Hit h = tri.hit(alongZ(1, 1), obj, 0, INF);

        assertTrue(h.hits());
        assertEquals(2, h.getParameter(), 1e-6);
        assertSame(obj, h.get());
    }

    @Test
    void getPoint_isTheRaysPointLiftedAlongTheNormal_asTheCourses() {
        final Hit h = tri.hit(alongZ(1, 1), obj, 0, INF);

        assertTrue(h.hits());
        // The course: ray.eval(r).add(n.scale(0.0001f)), n = (0, 0, -1).
        Bits.assertBitsEqual(new Ray(new Point(1, 1, 0), Vec3.Z).eval(2).add(new Vec3(0, 0, -1).scale(0.0001f)),
                h.getPoint(), "point");
        Bits.assertBitsEqual(new Point(1, 1, 2), h.getSurfacePoint(), "surface point");
    }

    @Test
    void hit_nearerThanEps_misses() {
        final Ray start = new Ray(new Point(1, 1, 2 - Constants.EPS / 2), Vec3.Z);
        final Ray justBeyond = new Ray(new Point(1, 1, 2 - 2 * Constants.EPS), Vec3.Z);

        assertFalse(tri.hit(start, obj, 0, INF).hits());
        assertTrue(tri.hit(justBeyond, obj, 0, INF).hits());
    }

    @Test
    void hit_missInsideTheBox_isALazyTestWithDistanceZero() {
        // The course's triangle returns its LazyHitTest whenever the box is entered.
        final Triangle tilted = new Triangle(new Point(0, 0, 0), new Point(4, 0, 4), new Point(0, 4, 0));
        final Hit h = tilted.hit(new Ray(new Point(3.5f, 3.5f, -1), Vec3.Z), obj, 0, INF);

        assertTrue(h instanceof LazyHitTest);
        assertFalse(h.hits());
        assertEquals(0, h.getParameter());
        assertSame(obj, h.get());
    }

    @Test
    void hit_beforeHitsIsAsked_reportsDistanceZero() {
        // As the course's lazy test: nothing is computed until hits() is asked.
        final Hit h = tri.hit(alongZ(1, 1), obj, 0, INF);

        assertEquals(0, h.getParameter());
        assertTrue(h.hits());
        assertEquals(2, h.getParameter(), 1e-6);
    }

    @Test
    void hit_boxMissed_isHitNo() {
        assertSame(Hit.No.get(), tri.hit(alongZ(5, 5), obj, 0, INF));
    }

    @Test
    void hit_normal_isCMinusACrossBMinusA() {
        final Hit h = tri.hit(alongZ(1, 1), obj, 0, INF);

        assertEquals(new Vec3(0, 0, -1), h.getNormal());
    }

    @Test
    void hit_uv_isBarycentricWeightsOfBAndC() {
        final Hit h = tri.hit(alongZ(1, 2), obj, 0, INF);

        assertTrue(h.hits());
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
    void hit_boxOutsideInterval_misses() {
        assertFalse(tri.hit(alongZ(1, 1), obj, 0, 1.9f).hits());
        assertFalse(tri.hit(alongZ(1, 1), obj, 2.1f, INF).hits());
    }

    @Test
    void hit_weightBelowTmin_missesAsTheCourses() {
        // The course's test compares the barycentric weight of c with [tmin, tmax]: here it is 0.75,
        // the distance 2.
        assertFalse(tri.hit(alongZ(0.5f, 3), obj, 0.8f, INF).hits());
        assertTrue(tri.hit(alongZ(0.5f, 3), obj, 0.7f, INF).hits());
    }

    @Test
    void hit_distanceBeyondTmaxInsideBox_hitsAsTheCourses() {
        // Only the box test bounds the distance: the tilted triangle's box spans distances 1 to 5.
        final Triangle tilted = new Triangle(Point.ORIGIN, new Point(4, 0, 4), new Point(0, 4, 0));
        final Ray ray = new Ray(new Point(3, 0.5f, -1), Vec3.Z);

        final Hit h = tilted.hit(ray, new StandardObj(tilted, new SingleColor(Color.RED)), 0, 3);

        assertTrue(h.hits());
        assertEquals(4, h.getParameter(), 1e-6);
    }

    @Test
    void hitWithin_distanceOutsideInterval_misses() {
        final Triangle tilted = new Triangle(Point.ORIGIN, new Point(4, 0, 4), new Point(0, 4, 0));
        final Ray ray = new Ray(new Point(3, 0.5f, -1), Vec3.Z);
        final Obj o = new StandardObj(tilted, new SingleColor(Color.RED));

        assertFalse(tilted.hitWithin(ray, o, 0, 3).hits());
        assertFalse(tilted.hitWithin(ray, o, 4.5f, INF).hits());
        assertTrue(tilted.hitWithin(ray, o, 3.5f, 4.5f).hits());
    }

    @Test
    void hitWithin_weightOutsideInterval_hits() {
        assertTrue(tri.hitWithin(alongZ(0.5f, 3), obj, 0.8f, INF).hits());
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
    void hashCode_isTheCoursesExclusiveOr() {
        final Point a = new Point(0, 0, 2);
        final Vec3 u = new Vec3(4, 0, 0), v = new Vec3(0, 4, 0);

        assertEquals(a.hashCode() ^ u.hashCode() ^ v.hashCode(), tri.hashCode());
    }

    @Test
    void equals_otherVertexOrder_notEqual() {
        assertNotEquals(tri, new Triangle(new Point(4, 0, 2), new Point(0, 0, 2), new Point(0, 4, 2)));
    }

    @Test
    void getPoint_shadowRaysTowardLightsInFront_neverHitTheirOwnTriangle() {
        // A tilted triangle, and shadow rays started at getPoint() as course solutions start them.
        final Triangle tilted = new Triangle(new Point(-3.1f, 0.7f, 2.3f), new Point(2.9f, -1.3f, 4.1f),
                new Point(0.4f, 3.7f, 1.9f));
        final Obj o = new StandardObj(tilted, new SingleColor(Color.RED));
        final SplittableRandom random = new SplittableRandom(18);
        int rays = 0;
        for (int i = 0; i < 10_000; i++) {
            final Point from = new Point((float) random.nextDouble(-10, 10), (float) random.nextDouble(-10, 10), -20);
            final Point target = new Point((float) random.nextDouble(-1, 1), (float) random.nextDouble(0, 2), 3);
            final Hit h = tilted.hit(new Ray(from, target.sub(from).normalized()), o, 0, INF);
            if (!h.hits())
                continue;
            final Vec3 l = new Vec3((float) random.nextDouble(-1, 1), (float) random.nextDouble(-1, 1),
                    (float) random.nextDouble(-1, 1)).normalized();
            if (!(h.getNormal().dot(l) > 0))
                continue;
            rays++;
            assertFalse(tilted.hit(new Ray(h.getPoint(), l), o, 0, INF).hits(), "shadow ray " + i + " hit its own triangle");
        }
        assertTrue(rays > 2000, "only " + rays + " shadow rays");
    }
}
