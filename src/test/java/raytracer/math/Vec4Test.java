package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.assertFalse;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class Vec4Test {

    @Test
    void get_indexOutOfRange_throws() {
        final Vec3 v = new Vec3(1, 2, 3);

        assertThrows(IllegalArgumentException.class, () -> v.get(4));
    }

    @Test
    void get_eachIndex_returnsComponent() {
        final Point p = new Point(1, 2, 3);

        assertEquals(1, p.get(0));
        assertEquals(2, p.get(1));
        assertEquals(3, p.get(2));
        assertEquals(1, p.get(3));
    }

    @Test
    void combine_scaleAndAdd_isThisPlusRTimesB() {
        final Vec3 r = new Vec3(1, 2, 3).combine(2, new Vec3(1, 1, 1));

        assertEquals(new Vec3(3, 4, 5), r);
    }

    @Test
    void combine_twoScales_isSThisPlusRB() {
        final Vec3 r = new Vec3(1, 2, 3).combine(2, 3, new Vec3(1, 0, -1));

        assertEquals(new Vec3(5, 4, 3), r);
    }

    @Test
    void blend_half_isMidpoint() {
        assertEquals(new Vec3(1, 1, 1), new Vec3(2, 0, 2).blend(0.5f, new Vec3(0, 2, 0)));
    }

    @Test
    void avgRunning_fourSamples_isTheirMean() {
        final Color[] samples = { Color.WHITE, Color.BLACK, Color.RED, Color.BLUE };
        Color mean = Color.BLACK;

        for (int n = 0; n < samples.length; n++)
            mean = mean.avg(samples[n], n);

        assertEquals(new Color(0.5f, 0.25f, 0.5f), mean);
    }

    @Test
    void avg_twoAndThree_areMeans() {
        assertEquals(new Vec3(1, 1, 1), new Vec3(0, 2, 1).avg(new Vec3(2, 0, 1)));
        assertEquals(new Vec3(1, 2, 3), new Vec3(0, 0, 0).avg(new Vec3(1, 2, 3), new Vec3(2, 4, 6)));
    }

    @Test
    void minMax_componentWise() {
        final Vec3 a = new Vec3(1, 5, 3), b = new Vec3(4, 2, 6), c = new Vec3(0, 9, 4);

        assertEquals(new Vec3(1, 2, 3), a.min(b));
        assertEquals(new Vec3(4, 5, 6), a.max(b));
        assertEquals(new Vec3(0, 2, 3), a.min(b, c));
        assertEquals(new Vec3(4, 9, 6), a.max(b, c));
    }

    @Test
    void mulInvNeg_componentWise() {
        final Vec3 v = new Vec3(2, -4, 0.5f);

        assertEquals(new Vec3(4, 16, 0.25f), v.mul(v));
        assertEquals(new Vec3(0.5f, -0.25f, 2), v.inv());
        assertEquals(new Vec3(-2, 4, -0.5f), v.neg());
    }

    @Test
    void dot_vec3OnPoint_ignoresW() {
        final Point p = new Point(1, 2, 3);

        assertEquals(14, p.dot(new Vec3(1, 2, 3)));
        assertEquals(15, p.dot(1, 2, 3, 1));
    }

    @Test
    void isNeg_negativeComponent_isOne() {
        final Vec3 v = new Vec3(-1, 0, 1);

        assertEquals(1, v.isNeg(0));
        assertEquals(0, v.isNeg(1));
        assertEquals(0, v.isNeg(2));
    }

    @Test
    void isFinite_nanOrInfinity_isFalse() {
        assertTrue(new Vec3(1, 2, 3).isFinite());
        assertTrue(new Vec3(Float.NaN, 0, 0).isNan());
        assertTrue(Vec3.INF.isInfinity());
        assertFalse(Vec3.INF.isFinite());
    }

    @Test
    void equals_withinEps_isTrue() {
        assertEquals(new Vec3(1, 2, 3), new Vec3(1 + Constants.EPS / 2, 2, 3));
    }

    @Test
    void equals_beyondEps_isFalse() {
        assertNotEquals(new Vec3(1, 2, 3), new Vec3(1 + 3 * Constants.EPS, 2, 3));
    }

    @Test
    void equals_nanVectors_areEqualOnlyToNan() {
        final Vec3 nan = new Vec3(Float.NaN, 0, 0);

        assertEquals(nan, new Vec3(0, Float.NaN, 0));
        assertNotEquals(nan, Vec3.ZERO);
        assertNotEquals(Vec3.ZERO, nan);
    }

    @Test
    void equals_infinities_areNotEqualAsInTheCourse() {
        assertNotEquals(Vec3.INF, Vec3.INF);
    }

    @Test
    void equals_otherClassWithEqualComponents_isTrueAsInTheCourse() {
        assertEquals(new Vec3(1, 0.5f, 0), new Color(1, 0.5f, 0));
        assertEquals(new Vec2(1, 2), new Vec3(1, 2, 0));
        assertNotEquals(new Vec3(1, 2, 3), new Point(1, 2, 3));
    }

    @Test
    void hashCode_isTheCoursesExclusiveOrOfTheBits() {
        final Vec3 v = new Vec3(1.5f, -2, 3);

        assertEquals(Float.floatToIntBits(1.5f) ^ Float.floatToIntBits(-2) ^ Float.floatToIntBits(3)
                ^ Float.floatToIntBits(0) ^ 0x75CA01D3, v.hashCode());
    }

    @Test
    void minMax_keepThisComponentOnEqualityAndIgnoreNan_asTheCourses() {
        final Vec3 plusZero = new Vec3(0, 1, 1), minusZero = new Vec3(-0f, Float.NaN, 1);

        assertEquals(Float.floatToRawIntBits(0f), Float.floatToRawIntBits(plusZero.min(minusZero).x()));
        assertEquals(1, plusZero.min(minusZero).y());
        assertEquals(1, plusZero.max(minusZero).y());
        assertTrue(Float.isNaN(minusZero.max(plusZero).y()));
    }

    @Test
    void toString_isTheCoursesFormat() {
        assertEquals(String.format("[%f %f %f]", 1f, 2.5f, -3f), new Vec3(1, 2.5f, -3).toString());
        assertEquals(String.format("[%f %f %f]", 1f, 2.5f, -3f), new Point(1, 2.5f, -3).toString());
        assertEquals(String.format("[%f %f]", 1f, 2.5f), new Vec2(1, 2.5f).toString());
    }

    @Test
    void copyConstructor_copiesTheComponents() {
        final class Copy extends Vec4<Copy, Copy> {
            Copy(final Copy v) {
                super(v);
            }

            Copy(final float x, final float y, final float z, final float w) {
                super(x, y, z, w);
            }

            @Override
            protected Copy create(final float x, final float y, final float z, final float w) {
                return new Copy(x, y, z, w);
            }
        }

        assertEquals(new Copy(1, 2, 3, 4), new Copy(new Copy(1, 2, 3, 4)));
    }
}
