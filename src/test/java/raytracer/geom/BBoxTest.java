package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Hit;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

@Tag("project")
class BBoxTest {

    private static final BBox UNIT = BBox.create(new Point(0, 0, 0), new Point(1, 1, 1));

    @Test
    void create_anyTwoCorners_givesMinAndMax() {
        final BBox b = BBox.create(new Point(1, 0, 5), new Point(0, 2, 3));

        assertEquals(new Point(0, 0, 3), b.getMin());
        assertEquals(new Point(1, 2, 5), b.getMax());
    }

    @Test
    void surround_twoBoxes_containsBoth() {
        final BBox b = BBox.surround(UNIT, BBox.create(new Point(-1, 0.5f, 0.5f), new Point(0, 3, 0.5f)));

        assertEquals(BBox.create(new Point(-1, 0, 0), new Point(1, 3, 1)), b);
    }

    @Test
    void surround_withEmpty_isTheOtherBox() {
        assertEquals(UNIT, BBox.surround(BBox.EMPTY, UNIT));
        assertEquals(UNIT, BBox.surround(UNIT, BBox.EMPTY));
    }

    @Test
    void intersects_overlapping_isTrue() {
        assertTrue(UNIT.intersects(BBox.create(new Point(0.5f, 0.5f, 0.5f), new Point(2, 2, 2))));
        assertFalse(UNIT.intersects(BBox.create(new Point(1.5f, 0, 0), new Point(2, 1, 1))));
    }

    @Test
    void intersects_touching_isFalseAsInTheCourse() {
        assertFalse(UNIT.intersects(BBox.create(new Point(1, 0, 0), new Point(2, 1, 1))));
    }

    @Test
    void intersects_flatBoxWithItself_isFalseAsInTheCourse() {
        final BBox flat = BBox.create(new Point(0.2f, 0.5f, 0.2f), new Point(0.8f, 0.5f, 0.8f));

        assertTrue(UNIT.intersects(flat));
        assertFalse(flat.intersects(flat));
    }

    @Test
    void equals_inf_isFalseAsInTheCourse() {
        // Infinite corners are never within EPS of each other (Constants.isEqual).
        assertNotEquals(BBox.INF, BBox.INF);
    }

    @Test
    void hashCodeAndToString_areTheCourses() {
        assertEquals(0xf6a2810d ^ UNIT.getMin().hashCode() ^ UNIT.getMax().hashCode(), UNIT.hashCode());
        assertEquals(String.format("%s-%s", UNIT.getMin(), UNIT.getMax()), UNIT.toString());
    }

    @Test
    void hit_rayThroughBox_isYes() {
        final Ray r = new Ray(new Point(0.5f, 0.5f, -5), Vec3.Z);

        assertSame(Hit.Yes.get(), UNIT.hit(r, 0, Float.POSITIVE_INFINITY));
    }

    @Test
    void hit_rayBesideBox_isNo() {
        final Ray r = new Ray(new Point(1.5f, 0.5f, -5), Vec3.Z);

        assertSame(Hit.No.get(), UNIT.hit(r, 0, Float.POSITIVE_INFINITY));
    }

    @Test
    void hit_boxBeyondTmax_isNo() {
        final Ray r = new Ray(new Point(0.5f, 0.5f, -5), Vec3.Z);

        assertFalse(UNIT.hit(r, 0, 4).hits());
        assertTrue(UNIT.hit(r, 0, 5).hits());
    }

    @Test
    void hit_rayInBoundaryPlane_isConservativelyYes() {
        final Ray r = new Ray(new Point(0, 0.5f, -5), Vec3.Z);

        assertTrue(UNIT.hit(r, 0, Float.POSITIVE_INFINITY).hits());
    }

    @Test
    void hit_flatBox_isHit() {
        final BBox flat = BBox.create(new Point(-1, 0, -1), new Point(1, 0, 1));

        assertTrue(flat.hit(new Ray(new Point(0, 1, 0), new Vec3(0, -1, 0)), 0, Float.POSITIVE_INFINITY).hits());
    }

    @Test
    void hit_infBox_alwaysYes() {
        assertTrue(BBox.INF.hit(new Ray(new Point(1, 2, 3), Vec3.X), 0, Float.POSITIVE_INFINITY).hits());
    }

    @Test
    void equalsHashCode_sameCorners_equal() {
        final BBox a = BBox.create(new Point(1, 2, 3), new Point(4, 5, 6));
        final BBox b = BBox.create(new Point(4, 5, 6), new Point(1, 2, 3));

        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
    }

    @Test
    void toString_namesBothCorners() {
        final String s = UNIT.toString();

        assertTrue(s.contains("0.0") && s.contains("1.0"), s);
    }
}
