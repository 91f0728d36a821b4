package raytracer.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.mesh.TriangleMesh;

@Tag("project")
class ModelsTest {

    /** Sums the course normals' outward components: positive for a mesh wound outwards. */
    private static int inwardTriangles(final TriangleMesh m) {
        final float[] centre = new float[3];
        for (int v = 0; v < m.vertexCount(); v++)
            for (int k = 0; k < 3; k++)
                centre[k] += m.coordinate(v, k) / m.vertexCount();
        int inward = 0;
        for (int t = 0; t < m.triangleCount(); t++) {
            final float[][] p = new float[3][3];
            for (int c = 0; c < 3; c++)
                for (int k = 0; k < 3; k++)
                    p[c][k] = m.coordinate(m.corner(t, c), k) - centre[k];
            final float[] u = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
            final float[] w = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
            final float nx = u[1] * w[2] - u[2] * w[1], ny = u[2] * w[0] - u[0] * w[2], nz = u[0] * w[1] - u[1] * w[0];
            if (nx * p[0][0] + ny * p[0][1] + nz * p[0][2] <= 0)
                inward++;
        }
        return inward;
    }

    @Test
    void bumpyBall_size_andOutwardNormals() {
        final TriangleMesh ball = Models.bumpyBall(40, 50);

        assertEquals(2 * 39 * 50, ball.triangleCount());
        assertEquals(0, inwardTriangles(ball));
    }

    @Test
    void bumpyBall_benchmarkSize_hasAMillionTriangles() {
        assertTrue(Models.bumpyBall(708, 708).triangleCount() >= 1_000_000);
    }

    @Test
    void pebble_isWoundOutwards() {
        assertEquals(0, inwardTriangles(Models.pebble()));
    }
}
