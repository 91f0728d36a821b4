package raytracer.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class OrientationTest {

    /** m · v. */
    private static double[] apply(final double[] m, final double... v) {
        return new double[] { m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
                m[6] * v[0] + m[7] * v[1] + m[8] * v[2] };
    }

    /** A square pyramid of height 2 on a base in y = 0: it stands upright, y up. */
    private static final float[] PYRAMID = { -1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0, 1, 0, 2, 0 };
    private static final int[] PYRAMID_FACES = { 0, 1, 2, 0, 2, 3, 0, 4, 1, 1, 4, 2, 2, 4, 3, 3, 4, 0 };

    /** The pyramid with its up along the axis: its points turned by the inverse of {@link Orientation#up}. */
    private static TriangleMesh pyramidUp(final String axis) {
        final double[] u = Orientation.up(axis);
        final double[] inverse = { u[0], u[3], u[6], u[1], u[4], u[7], u[2], u[5], u[8] };
        return new TriangleMesh(PYRAMID, PYRAMID_FACES).transformed(inverse, 0, 0, 0);
    }

    @Test
    void up_eachAxis_turnsThatAxisToPlusY() {
        final double[][] axes = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, -1 } };
        for (int i = 0; i < axes.length; i++)
            assertArrayEquals(new double[] { 0, 1, 0 }, apply(Orientation.up(Orientation.AXES.get(i)), axes[i]),
                    Orientation.AXES.get(i));
    }

    @Test
    void up_z_isTheSceneFilesRotateMinus90AboutX() {
        assertArrayEquals(Orientation.rotation(-90, 0, 0), Orientation.up("z"), 1e-15);
    }

    @Test
    void up_otherName_throws() {
        assertThrows(IllegalArgumentException.class, () -> Orientation.up("w"));
    }

    @Test
    void times_appliesTheRightFactorFirst() {
        final double[] m = Orientation.times(Orientation.rotation(0, 90, 0), Orientation.up("x"));

        // x turns up to y, which a turn about y leaves where it is; z turns to x.
        assertArrayEquals(new double[] { 0, 1, 0 }, apply(m, 1, 0, 0), 1e-15);
        assertArrayEquals(new double[] { 1, 0, 0 }, apply(m, 0, 0, 1), 1e-15);
    }

    @Test
    void guessUp_standingOnAFlatBase_isAwayFromIt() {
        for (final String axis : Orientation.AXES)
            assertEquals(axis, Orientation.guessUp(pyramidUp(axis)).axis(), axis);
    }

    @Test
    void guessUp_nothingFlat_isY() {
        final Orientation.Guess g = Orientation.guessUp(SubdividedOctahedron.generate(3, d -> 1));

        assertEquals("y", g.axis());
        assertEquals("no side of its box is flat enough to stand on; y is what most OBJ files mean", g.reason());
    }
}
