package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class ConstantsTest {

    @Test
    void isZero_withinEps_isTrue() {
        assertTrue(Constants.isZero(Constants.EPS));
        assertTrue(Constants.isZero(-Constants.EPS / 2));
        assertFalse(Constants.isZero(2 * Constants.EPS));
    }

    @Test
    void isEqual_withTolerance_comparesDifference() {
        assertTrue(Constants.isEqual(1, 1 + Constants.EPS / 2));
        assertFalse(Constants.isEqual(1, 1.1f));
        assertTrue(Constants.isEqual(1, 1.1f, 0.2f));
        // As the course's: infinities differ by NaN, which is not within any tolerance.
        assertFalse(Constants.isEqual(Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY));
        assertFalse(Constants.isEqual(Float.NaN, Float.NaN));
    }
}
