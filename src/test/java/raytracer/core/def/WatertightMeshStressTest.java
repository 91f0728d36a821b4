package raytracer.core.def;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import raytracer.core.Obj;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;
import raytracer.shade.SingleColor;

/**
 * Rays from inside a closed mesh aimed exactly at its vertices and edge midpoints, where a
 * non-watertight triangle test lets rays slip between neighbours, must all hit the mesh, through
 * either accelerator and far from the world origin.
 */
@Tag("project")
class WatertightMeshStressTest {

    private static final SingleColor WHITE = new SingleColor(Color.WHITE);

    @ParameterizedTest(name = "offset {0}")
    @ValueSource(floats = { 0, 1e2f, 1e4f })
    void hit_raysThroughEveryVertexAndEdgeMidpoint_neverEscape(final float offset) {
        final TriangleMesh mesh = SubdividedOctahedron.generate(4, d -> 1 + 0.2 * d[0] * d[1]);
        final Vec3 shift = new Vec3(offset, offset, offset);
        final Point[] v = new Point[mesh.vertexCount()];
        for (int i = 0; i < v.length; i++)
            v[i] = new Point(mesh.coordinate(i, 0), mesh.coordinate(i, 1), mesh.coordinate(i, 2)).add(shift);
        final BVH bvh = new BVH();
        final SimpleAccelerator list = new SimpleAccelerator();
        final Set<Long> edges = new HashSet<>();
        final List<Point> targets = new ArrayList<>(List.of(v));
        for (int t = 0; t < mesh.triangleCount(); t++) {
            final Obj tri = new StandardObj(
                    GeomFactory.createTriangle(v[mesh.corner(t, 0)], v[mesh.corner(t, 1)], v[mesh.corner(t, 2)]), WHITE);
            bvh.add(tri);
            list.add(tri);
            for (int c = 0; c < 3; c++) {
                final int a = mesh.corner(t, c), b = mesh.corner(t, (c + 1) % 3);
                if (edges.add(((long) Math.min(a, b) << 32) | Math.max(a, b)))
                    targets.add(v[a].avg(v[b]));
            }
        }
        bvh.buildBVH();
        assertEquals(2048, mesh.triangleCount());

        final SplittableRandom random = new SplittableRandom(5);
        int escapedList = 0, escapedBvh = 0;
        for (final Point target : targets) {
            final Point inside = Point.ORIGIN.add(shift).add(new Vec3((float) random.nextDouble(-0.1, 0.1),
                    (float) random.nextDouble(-0.1, 0.1), (float) random.nextDouble(-0.1, 0.1)));
            final Ray ray = new Ray(inside, target.sub(inside).normalized());
            if (!list.hit(ray, null, 0, Float.POSITIVE_INFINITY).hits())
                escapedList++;
            if (!bvh.hit(ray, null, 0, Float.POSITIVE_INFINITY).hits())
                escapedBvh++;
        }

        assertEquals(0, escapedList, "rays escaping through the SimpleAccelerator of " + targets.size());
        assertEquals(0, escapedBvh, "rays escaping through the BVH of " + targets.size());
    }
}
