package raytracer.kernel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class SurfaceKernelTest {

    /** One face of an octahedron inscribed in the unit sphere, with the sphere's normals at its corners. */
    private static final float[] V = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    private static final float[] N = V.clone();

    @Test
    void shadowPoint_flatFaceOfASphereMesh_liftsThePointTowardTheSphere() {
        final float s = 1 / 3f, r = 1 / 3f;
        final float p = 1 / 3f; // the face's centre, at distance 1/√3 from the sphere's centre
        final float[] out = new float[SurfaceKernel.SIZE];

        SurfaceKernel.shadowPoint(V, 0, 3, 6, N, 0, 3, 6, s, r, p, p, p, 0.57735f, 0.57735f, 0.57735f, out);

        final double lifted = Math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        assertTrue(lifted > Math.sqrt(3) / 3 + 0.1 && lifted <= 1, "distance from the centre " + lifted);
    }

    @Test
    void shadowPoint_atACorner_isThatCorner() {
        final float[] out = new float[SurfaceKernel.SIZE];

        SurfaceKernel.shadowPoint(V, 0, 3, 6, N, 0, 3, 6, 0, 0, 1, 0, 0, 1, 0, 0, out);

        assertEquals(1f, out[0]);
        assertEquals(0f, out[1]);
    }

    @Test
    void smoothNormal_mixOppositeToTheGeometricNormal_isTurnedToItsSide() {
        final float[] out = new float[SurfaceKernel.SIZE];

        SurfaceKernel.smoothNormal(new float[] { 0, 0, 1, 0, 0, 1, 0, 0, 1 }, 0, 3, 6, 0.2f, 0.3f, 0, 0, -1, out);

        assertEquals(-1f, out[SurfaceKernel.NORMAL + 2]);
    }

    @Test
    void smoothNormal_mixThatVanishes_isTheGeometricNormal() {
        final float[] out = new float[SurfaceKernel.SIZE];

        SurfaceKernel.smoothNormal(new float[] { 0, 0, 1, 0, 0, -1, 0, 0, 0 }, 0, 3, 6, 0.5f, 0, 1, 0, 0, out);

        assertEquals(1f, out[SurfaceKernel.NORMAL]);
    }

    @Test
    void triangleUV_atTheCorners_isTheCornersCoordinates_andMixesBetween() {
        final float[] t = { 9, 9, 0.25f, 0.5f, 1, 0, 0.5f, 2 };
        final float[] out = new float[SurfaceKernel.SIZE];

        SurfaceKernel.triangleUV(t, 2, 4, 6, 0, 0, out);
        assertEquals(0.25f, out[SurfaceKernel.UV]);
        assertEquals(0.5f, out[SurfaceKernel.UV + 1]);
        SurfaceKernel.triangleUV(t, 2, 4, 6, 1, 0, out);
        assertEquals(1, out[SurfaceKernel.UV]);
        SurfaceKernel.triangleUV(t, 2, 4, 6, 0.5f, 0.5f, out);
        assertEquals(0.75f, out[SurfaceKernel.UV]);
        assertEquals(1, out[SurfaceKernel.UV + 1]);
    }
}
