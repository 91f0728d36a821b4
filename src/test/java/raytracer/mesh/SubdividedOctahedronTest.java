package raytracer.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.Map;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class SubdividedOctahedronTest {

    @Test
    void generate_level_hasEightTimesFourToTheLevelTriangles() {
        assertEquals(8, SubdividedOctahedron.generate(0, d -> 1).triangleCount());
        assertEquals(2048, SubdividedOctahedron.generate(4, d -> 1).triangleCount());
    }

    @Test
    void generate_everyEdge_isSharedByExactlyTwoTrianglesInOppositeDirections() {
        final TriangleMesh m = SubdividedOctahedron.generate(3, d -> 1);
        final Map<Long, Integer> directed = new HashMap<>();
        for (int t = 0; t < m.triangleCount(); t++)
            for (int c = 0; c < 3; c++)
                directed.merge(((long) m.corner(t, c) << 32) | m.corner(t, (c + 1) % 3), 1, Integer::sum);

        for (final Map.Entry<Long, Integer> e : directed.entrySet()) {
            final long reverse = (e.getKey() << 32) | (e.getKey() >>> 32);
            assertEquals(1, e.getValue(), "edge used twice in one direction");
            assertEquals(1, directed.getOrDefault(reverse, 0), "edge without its opposite");
        }
    }

    @Test
    void generate_courseNormals_pointOutwards() {
        final TriangleMesh m = SubdividedOctahedron.generate(2, d -> 2);
        for (int t = 0; t < m.triangleCount(); t++) {
            final float[][] p = new float[3][3];
            for (int c = 0; c < 3; c++)
                for (int k = 0; k < 3; k++)
                    p[c][k] = m.coordinate(m.corner(t, c), k);
            // The course's normal is (c − a) × (b − a).
            final float[] u = sub(p[2], p[0]), v = sub(p[1], p[0]);
            final float[] n = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };

            assertTrue(n[0] * p[0][0] + n[1] * p[0][1] + n[2] * p[0][2] > 0, "triangle " + t + " faces inwards");
        }
    }

    private static float[] sub(final float[] a, final float[] b) {
        return new float[] { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
    }
}
