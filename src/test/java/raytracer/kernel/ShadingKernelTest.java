package raytracer.kernel;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class ShadingKernelTest {

    @Test
    void evenSquare_floorsNegativeCoordinates() {
        assertTrue(ShadingKernel.evenSquare(0.5f, 0.5f, 1));
        assertFalse(ShadingKernel.evenSquare(-0.5f, 0.5f, 1));
        assertTrue(ShadingKernel.evenSquare(-0.5f, -0.5f, 1));
        assertFalse(ShadingKernel.evenSquare(2.5f, 0.5f, 2));
    }

    @Test
    void addPhongLight_diffuse_isLightTimesBaseTimesFactorClamped() {
        final float[] c = { 0.1f, 0.9f, 0 };
        ShadingKernel.addPhongLight(c, 0.5f, 1, 1, 1, 1, 0.5f, 0.4f, 0, 1, 1);

        assertArrayEquals(new float[] { 0.1f + 0.4f * 0.5f, 1, 0.4f * 0.5f }, c);
    }

    @Test
    void addPhongLight_mirrorAwayFromTheLight_addsNoSpecular() {
        final float[] c = { 0, 0, 0 };
        ShadingKernel.addPhongLight(c, 0, 0, 0, 1, 1, 1, 0, 1, 10, -0.5f);

        assertArrayEquals(new float[] { 0, 0, 0 }, c);
    }

    @Test
    void addPhongLight_mirrorTowardTheLight_addsSpecularPower() {
        final float[] c = { 0, 0, 0 };
        ShadingKernel.addPhongLight(c, 0, 0, 0, 1, 0.5f, 1, 0, 0.5f, 2, 0.5f);

        assertArrayEquals(new float[] { 0.125f, 0.0625f, 0.125f }, c);
    }

    @Test
    void addPhongLight_nanMirror_keepsTheNanAsTheCourseDoes() {
        final float[] c = { 0, 0, 0 };
        ShadingKernel.addPhongLight(c, 0, 0, 0, 1, 1, 1, 0, 1, 10, Float.NaN);

        assertTrue(Float.isNaN(c[0]) && Float.isNaN(c[1]) && Float.isNaN(c[2]));
    }

    /** A 2 × 2 image: red and green on top, blue and white below. */
    private static final int[] FOUR = { 0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF };

    private static float[] texture(final float u, final float v) {
        final float[] c = new float[3];
        ShadingKernel.texture(FOUR, 2, 2, u, v, 1, 1, 1, c);
        return c;
    }

    @Test
    void texture_atATexelsCentre_isThatTexel_vZeroAtTheBottom() {
        assertArrayEquals(new float[] { 1, 0, 0 }, texture(0.25f, 0.75f));
        assertArrayEquals(new float[] { 0, 0, 1 }, texture(0.25f, 0.25f));
        assertArrayEquals(new float[] { 1, 1, 1 }, texture(0.75f, 0.25f));
    }

    @Test
    void texture_betweenTexelCentres_mixesThemLinearly() {
        assertArrayEquals(new float[] { 0.5f, 0.5f, 0 }, texture(0.5f, 0.75f));
        assertArrayEquals(new float[] { 0.5f, 0.5f, 0.5f }, texture(0.5f, 0.5f));
        assertArrayEquals(new float[] { 0.75f, 0.25f, 0 }, texture(0.375f, 0.75f));
    }

    @Test
    void texture_repeats_theEdgeMixingTheOppositeTexels() {
        assertArrayEquals(texture(0.25f, 0.75f), texture(1.25f, -1.25f));
        assertArrayEquals(texture(0.375f, 0.75f), texture(-0.625f, 2.75f));
        // u = 0 lies halfway between the last column's centre and the first's.
        assertArrayEquals(new float[] { 0.5f, 0.5f, 0 }, texture(0, 0.75f));
    }

    @Test
    void texture_tint_multipliesAndClamps() {
        final float[] c = new float[3];
        ShadingKernel.texture(new int[] { 0xC04000 }, 1, 1, 0.3f, 0.6f, 1.5f, 3, 0.5f, c);

        assertArrayEquals(new float[] { 1, 3 * (64 / 255f), 0 }, c, 1e-7f);
    }

    @Test
    void texture_coordinateNotFinite_readsAsZero() {
        assertArrayEquals(texture(0, 0.75f), texture(Float.NaN, 0.75f));
    }
}
