package raytracer.check.course;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import raytracer.core.Shader;
import raytracer.core.def.Accelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.GeomFactory;
import raytracer.math.Point;
import raytracer.math.Vec3;

/**
 * A closed triangle mesh with shared vertices: an octahedron subdivided and pushed out to a bumpy
 * ball (radius 1 + 0.2·x·y, so that no symmetry of a sphere hides a leak).
 */
final class ClosedMesh {

    private final List<double[]> vertices;
    private final List<int[]> faces;

    private ClosedMesh(final List<double[]> vertices, final List<int[]> faces) {
        this.vertices = vertices;
        this.faces = faces;
    }

    /** The octahedron subdivided the given number of times: 8·4^levels triangles. */
    static ClosedMesh bumpyBall(final int levels) {
        final List<double[]> v = new ArrayList<>(List.of(new double[] { 1, 0, 0 }, new double[] { -1, 0, 0 },
                new double[] { 0, 1, 0 }, new double[] { 0, -1, 0 }, new double[] { 0, 0, 1 }, new double[] { 0, 0, -1 }));
        List<int[]> f = new ArrayList<>(List.of(new int[] { 0, 2, 4 }, new int[] { 2, 1, 4 }, new int[] { 1, 3, 4 },
                new int[] { 3, 0, 4 }, new int[] { 2, 0, 5 }, new int[] { 1, 2, 5 }, new int[] { 3, 1, 5 },
                new int[] { 0, 3, 5 }));
        for (int level = 0; level < levels; level++) {
            final Map<Long, Integer> midpoints = new HashMap<>();
            final List<int[]> finer = new ArrayList<>();
            for (final int[] t : f) {
                final int ab = midpoint(v, midpoints, t[0], t[1]), bc = midpoint(v, midpoints, t[1], t[2]),
                        ca = midpoint(v, midpoints, t[2], t[0]);
                finer.add(new int[] { t[0], ab, ca });
                finer.add(new int[] { ab, t[1], bc });
                finer.add(new int[] { ca, bc, t[2] });
                finer.add(new int[] { ab, bc, ca });
            }
            f = finer;
        }
        for (final double[] p : v) {
            final double n = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            final double radius = (1 + 0.2 * (p[0] / n) * (p[1] / n)) / n;
            for (int i = 0; i < 3; i++)
                p[i] *= radius;
        }
        return new ClosedMesh(v, f);
    }

    private static int midpoint(final List<double[]> v, final Map<Long, Integer> known, final int a, final int b) {
        final long key = (long) Math.min(a, b) << 32 | Math.max(a, b);
        return known.computeIfAbsent(key, k -> {
            final double[] p = v.get(a), q = v.get(b);
            v.add(new double[] { (p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2 });
            return v.size() - 1;
        });
    }

    int triangles() {
        return faces.size();
    }

    /**
     * Adds the mesh, moved by shift, to the accelerator through the course's factory and returns
     * the points rays should aim at: every vertex and every edge's midpoint.
     */
    List<Point> addTo(final Accelerator accel, final Shader shader, final Vec3 shift) {
        final Point[] p = new Point[vertices.size()];
        for (int i = 0; i < p.length; i++) {
            final double[] c = vertices.get(i);
            p[i] = new Point((float) c[0], (float) c[1], (float) c[2]).add(shift);
        }
        final List<Point> targets = new ArrayList<>(List.of(p));
        final Set<Long> edges = new HashSet<>();
        for (final int[] t : faces) {
            accel.add(new StandardObj(GeomFactory.createTriangle(p[t[0]], p[t[1]], p[t[2]]), shader));
            for (int c = 0; c < 3; c++) {
                final int a = t[c], b = t[(c + 1) % 3];
                if (edges.add((long) Math.min(a, b) << 32 | Math.max(a, b)))
                    targets.add(p[a].avg(p[b]));
            }
        }
        return targets;
    }
}
