package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.Bits;
import raytracer.core.Hit;
import raytracer.core.def.StandardObj;
import raytracer.kernel.GrazingRays;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class SphereTest {

    private static final float INF = Float.POSITIVE_INFINITY;

    private static Hit hit(final Primitive p, final Ray r, final float tmin, final float tmax) {
        return p.hit(r, new StandardObj(p, new SingleColor(Color.GRAY)), tmin, tmax);
    }

    /** Its box is tested before its kernel: a box that cut a cap off the sphere would lose these hits. */
    @Test
    void hit_raysGrazingItAtAnyScale_hitWhereItsKernelHits() {
        int hits = 0;
        for (final GrazingRays.Sphere s : GrazingRays.spheres(33, 20_000)) {
            final float[] r = s.ray();
            final float t = s.kernelDistance();

            final Hit h = hit(GeomFactory.createSphere(new Point(s.cx(), s.cy(), s.cz()), s.r()),
                    new Ray(new Point(r[0], r[1], r[2]), new Vec3(r[3], r[4], r[5])), 0, INF);

            assertEquals(!Float.isNaN(t), h.hits(), s::toString);
            if (h.hits())
                assertEquals(Float.floatToRawIntBits(t), Float.floatToRawIntBits(h.getParameter()));
            hits += h.hits() ? 1 : 0;
        }
        assertTrue(hits > 1500, hits + " hits");
    }

    @Test
    void hit_rayAtCentre_hitsNearSide() {
        final Primitive s = GeomFactory.createSphere(new Point(0, 0, 42), 10);

        final Hit h = hit(s, new Ray(Point.ORIGIN, Vec3.Z), 0, INF);

        assertTrue(h.hits());
        assertEquals(32, h.getParameter(), 1e-5);
        assertEquals(new Vec3(0, 0, -1), h.getNormal());
        assertEquals(new Point(0, 0, 32), h.getSurfacePoint());
        Bits.assertBitsEqual(Point.ORIGIN.combine(h.getParameter(), Vec3.Z).add(new Vec3(0, 0, -1).scale(0.0001f)),
                h.getPoint(), "point lifted along the normal, as the course's skeleton has it");
    }

    @Test
    void hit_rayStartingInside_misses() {
        final Primitive s = GeomFactory.createSphere(Point.ORIGIN, 2);

        assertFalse(hit(s, new Ray(Point.ORIGIN, Vec3.X), 0, INF).hits());
    }

    @Test
    void hit_nearRootBeforeTmin_missesEvenIfFarRootFits() {
        final Primitive s = GeomFactory.createSphere(new Point(0, 0, 10), 2);

        assertFalse(hit(s, new Ray(Point.ORIGIN, Vec3.Z), 9, INF).hits());
    }

    @Test
    void hit_nearRootBeyondTmax_misses() {
        final Primitive s = GeomFactory.createSphere(new Point(0, 0, 10), 2);

        assertFalse(hit(s, new Ray(Point.ORIGIN, Vec3.Z), 0, 7.9f).hits());
        assertTrue(hit(s, new Ray(Point.ORIGIN, Vec3.Z), 0, 8.1f).hits());
    }

    @Test
    void hit_rayPassingBeside_misses() {
        final Primitive s = GeomFactory.createSphere(new Point(0, 0, 10), 2);

        assertFalse(hit(s, new Ray(new Point(2.01f, 0, 0), Vec3.Z), 0, INF).hits());
    }

    @Test
    void hit_sphereBehind_misses() {
        final Primitive s = GeomFactory.createSphere(new Point(0, 0, -10), 2);

        assertFalse(hit(s, new Ray(Point.ORIGIN, Vec3.Z), 0, INF).hits());
    }

    @Test
    void hit_offCentre_normalIsOutwardUnit() {
        final Primitive s = GeomFactory.createSphere(new Point(0, 0, 10), 2);

        final Hit h = hit(s, new Ray(new Point(1, 0, 0), Vec3.Z), 0, INF);

        assertEquals(10 - (float) Math.sqrt(3), h.getParameter(), 1e-5);
        assertEquals(new Vec3(0.5f, 0, -(float) Math.sqrt(3) / 2), h.getNormal());
    }

    @Test
    void hit_uv_followsComputeSphereUV() {
        final Primitive s = GeomFactory.createSphere(new Point(0, 0, 10), 2);

        final Hit h = hit(s, new Ray(new Point(1, 0, 0), Vec3.Z), 0, INF);

        assertEquals(Util.computeSphereUV(h.getNormal()), h.getUV());
    }

    @Test
    void bbox_isCentrePlusMinusRadius() {
        assertEquals(BBox.create(new Point(-3, -2, -1), new Point(5, 6, 7)),
                GeomFactory.createSphere(new Point(1, 2, 3), 4).bbox());
    }

    @Test
    void equalsHashCode_sameCentreAndRadius() {
        final Primitive a = GeomFactory.createSphere(new Point(1, 2, 3), 42.2f);
        final Primitive b = GeomFactory.createSphere(new Point(1, 2, 3), 42.2f);

        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
        assertNotEquals(a, GeomFactory.createSphere(new Point(1, 2, 3), 42));
    }
}
