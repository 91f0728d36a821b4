package raytracer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import raytracer.math.Vec4;

/** Exact comparisons for tests of equality between two computations: the same float bits, not "within EPS". */
public final class Bits {

    private Bits() {
    }

    /** Every component of the vectors has the same bits (and the vectors the same class). */
    public static void assertBitsEqual(final Vec4<?, ?> expected, final Vec4<?, ?> actual, final String what) {
        assertEquals(expected.getClass(), actual.getClass(), what + ": class");
        for (int i = 0; i < 4; i++)
            assertEquals(Float.floatToRawIntBits(expected.get(i)), Float.floatToRawIntBits(actual.get(i)),
                    () -> what + ": " + expected + " and " + actual + " differ in their bits");
    }

    /** The arrays hold the same float bits, index for index. */
    public static void assertBitsEqual(final float[] expected, final float[] actual, final String what) {
        assertEquals(expected.length, actual.length, what + ": length");
        for (int i = 0; i < expected.length; i++)
            if (Float.floatToRawIntBits(expected[i]) != Float.floatToRawIntBits(actual[i]))
                throw new AssertionError(what + ": value " + i + " is " + expected[i] + " and " + actual[i]);
    }
}
