package raytracer.kernel;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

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
}
