package raytracer.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class TriangleMeshTest {

    /** A unit cube's 12 triangles: every edge between two faces is a right angle. */
    private static TriangleMesh cube() {
        final float[] v = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1 };
        final int[] t = { 0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6, 0, 4, 5, 0, 5, 1, 3, 2, 6, 3, 6, 7, 0, 3, 7, 0, 7, 4, 1, 5,
                6, 1, 6, 2 };
        return new TriangleMesh(v, t);
    }

    private static float[] cornerNormal(final TriangleMesh m, final int t, final int c) {
        final int n = m.cornerNormal(t, c);
        final float[] all = m.normalArray();
        return new float[] { all[3 * n], all[3 * n + 1], all[3 * n + 2] };
    }

    @Test
    void smooth_creaseBelowTheCubesRightAngles_keepsEachFacesOwnNormal() {
        final TriangleMesh creased = cube().smooth(30);

        // Triangle 0 lies in z = 0: every corner keeps that face's normal, whichever way the winding says.
        for (int c = 0; c < 3; c++) {
            final float[] n = cornerNormal(creased, 0, c);
            assertEquals(0, n[0], 1e-6);
            assertEquals(0, n[1], 1e-6);
            assertEquals(1, Math.abs(n[2]), 1e-6);
        }
    }

    @Test
    void smooth_creaseOf180_roundsTheCorners() {
        final float[] n = cornerNormal(cube().smooth(180), 0, 0);

        // The vertex (0, 0, 0) mixes three faces: the normal points along the diagonal.
        assertEquals(Math.abs(n[0]), Math.abs(n[1]), 1e-6);
        assertEquals(Math.abs(n[1]), Math.abs(n[2]), 1e-6);
    }

    @Test
    void transformed_rotation_turnsVerticesAndNormals() {
        final TriangleMesh smooth = cube().smooth(30);
        // 90 degrees about z: x goes to y.
        final TriangleMesh turned = smooth.transformed(new double[] { 0, -1, 0, 1, 0, 0, 0, 0, 1 }, 0, 0, 0);

        assertEquals(0, turned.coordinate(1, 0), 1e-6);
        assertEquals(1, turned.coordinate(1, 1), 1e-6);
        final float[] before = cornerNormal(smooth, 4, 0), after = cornerNormal(turned, 4, 0);
        assertEquals(-before[1], after[0], 1e-6);
        assertEquals(before[0], after[1], 1e-6);
    }

    @Test
    void transformed_singularMatrix_isRejected() {
        assertThrows(IllegalArgumentException.class,
                () -> cube().transformed(new double[] { 1, 0, 0, 0, 0, 0, 0, 0, 1 }, 0, 0, 0));
    }

    /** A triangle with texture coordinates at its corners. */
    private static TriangleMesh textured() {
        return new TriangleMesh(new float[] { 0, 0, 0, 1, 0, 0, 0, 1, 0 }, new int[] { 0, 1, 2 }, new float[0],
                new int[0], new float[] { 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f }, new int[] { 2, 1, 0 });
    }

    @Test
    void textureCoordinates_keptThroughPlacingAndShading() {
        final TriangleMesh placed = textured().transformed(2, 1, 0, 0).transformed(new double[] { 0, -1, 0, 1, 0, 0, 0,
                0, 1 }, 0, 0, 0).smooth().flat().smooth(30);

        assertTrue(placed.isTextured(0));
        assertEquals(2, placed.cornerTexture(0, 0));
        assertEquals(0.5f, placed.textureCoordinates()[4]);
    }

    @Test
    void untextured_dropsTheTextureCoordinates() {
        assertFalse(textured().untextured().isTextured(0));
    }

    @Test
    void new_textureIndexBeyondTheCoordinates_throws() {
        assertThrows(IllegalArgumentException.class, () -> new TriangleMesh(new float[] { 0, 0, 0, 1, 0, 0, 0, 1, 0 },
                new int[] { 0, 1, 2 }, new float[0], new int[0], new float[] { 0, 0 }, new int[] { 0, 0, 1 }));
    }
}
