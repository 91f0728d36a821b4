package raytracer.mesh;

import java.util.HashMap;
import java.util.Map;
import java.util.function.ToDoubleFunction;

/**
 * A closed, consistently wound triangle mesh made by subdividing an octahedron and pushing every
 * vertex out to a star-shaped surface around the origin: r(dir) times the unit direction. Level k
 * has 8·4<sup>k</sup> triangles; shared edges share their vertices exactly, so the mesh is watertight.
 */
public final class SubdividedOctahedron {

    private SubdividedOctahedron() {
    }

    /**
     * @param levels the number of 4-way subdivisions (0 gives the octahedron)
     * @param radius the distance from the origin of the vertex in each unit direction, given as
     *               {x, y, z}; a constant gives a sphere
     */
    public static TriangleMesh generate(final int levels, final ToDoubleFunction<double[]> radius) {
        if (levels < 0 || levels > 10)
            throw new IllegalArgumentException("subdivision level " + levels + " is not in 0..10");
        final Builder b = new Builder();
        final int[] axes = { b.vertex(1, 0, 0), b.vertex(-1, 0, 0), b.vertex(0, 1, 0), b.vertex(0, -1, 0),
                b.vertex(0, 0, 1), b.vertex(0, 0, -1) };
        int[] faces = new int[0];
        for (int sx = 0; sx < 2; sx++)
            for (int sy = 0; sy < 2; sy++)
                for (int sz = 0; sz < 2; sz++) {
                    final int x = axes[sx], y = axes[2 + sy], z = axes[4 + sz];
                    // (x, z, y) winds the positive octant so that the course normal (c − a) × (b − a) points out;
                    // an odd number of negative axes mirrors the corner and so flips its winding.
                    final boolean flip = ((sx + sy + sz) & 1) == 1;
                    faces = append(faces, flip ? new int[] { x, y, z } : new int[] { x, z, y });
                }
        for (int level = 0; level < levels; level++)
            faces = b.subdivide(faces);
        return b.mesh(faces, radius);
    }

    private static int[] append(final int[] a, final int[] b) {
        final int[] r = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, r, a.length, b.length);
        return r;
    }

    private static final class Builder {
        private double[] dirs = new double[3 * 64];
        private int count;
        private final Map<Long, Integer> midpoints = new HashMap<>();

        int vertex(final double x, final double y, final double z) {
            final double n = Math.sqrt(x * x + y * y + z * z);
            if (3 * count + 3 > dirs.length)
                dirs = java.util.Arrays.copyOf(dirs, 2 * dirs.length);
            dirs[3 * count] = x / n;
            dirs[3 * count + 1] = y / n;
            dirs[3 * count + 2] = z / n;
            return count++;
        }

        int midpoint(final int a, final int b) {
            final long key = ((long) Math.min(a, b) << 32) | Math.max(a, b);
            return midpoints.computeIfAbsent(key, k -> vertex(dirs[3 * a] + dirs[3 * b],
                    dirs[3 * a + 1] + dirs[3 * b + 1], dirs[3 * a + 2] + dirs[3 * b + 2]));
        }

        int[] subdivide(final int[] faces) {
            final int[] out = new int[4 * faces.length];
            int o = 0;
            for (int f = 0; f < faces.length; f += 3) {
                final int a = faces[f], b = faces[f + 1], c = faces[f + 2];
                final int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
                final int[] four = { a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca };
                System.arraycopy(four, 0, out, o, 12);
                o += 12;
            }
            midpoints.clear();
            return out;
        }

        TriangleMesh mesh(final int[] faces, final ToDoubleFunction<double[]> radius) {
            final float[] v = new float[3 * count];
            final double[] dir = new double[3];
            for (int i = 0; i < count; i++) {
                System.arraycopy(dirs, 3 * i, dir, 0, 3);
                final double r = radius.applyAsDouble(dir);
                for (int k = 0; k < 3; k++)
                    v[3 * i + k] = (float) (r * dir[k]);
            }
            return new TriangleMesh(v, faces);
        }
    }
}
