package raytracer.primitive;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Obj;
import raytracer.core.def.BVH;
import raytracer.core.def.StandardObj;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.shade.SingleColor;

@Tag("project")
class CourseBvhOrderTest {

    /** The leaves' order of the project's BVH over the triangles, as each triangle's rank. */
    private static int[] bvhRanks(final float[][] triangles) {
        final BVH bvh = new BVH();
        final Map<Obj, Integer> index = new IdentityHashMap<>();
        for (int i = 0; i < triangles.length; i++) {
            final float[] v = triangles[i];
            final Obj o = new StandardObj(GeomFactory.createTriangle(new Point(v[0], v[1], v[2]),
                    new Point(v[3], v[4], v[5]), new Point(v[6], v[7], v[8])), new SingleColor(Color.WHITE));
            index.put(o, i);
            bvh.add(o);
        }
        bvh.buildBVH();
        final int[] ranks = new int[triangles.length];
        int next = 0;
        final Deque<Obj> pending = new ArrayDeque<>();
        pending.push(bvh);
        while (!pending.isEmpty()) {
            final Obj o = pending.pop();
            if (o instanceof BVH)
                for (int i = ((BVH) o).getObjects().size() - 1; i >= 0; i--)
                    pending.push(((BVH) o).getObjects().get(i));
            else
                ranks[index.get(o)] = next++;
        }
        return ranks;
    }

    private static float[] minimumPoints(final float[][] triangles) {
        final float[] mins = new float[3 * triangles.length];
        for (int i = 0; i < triangles.length; i++)
            for (int k = 0; k < 3; k++)
                mins[3 * i + k] = Math.min(triangles[i][k], Math.min(triangles[i][3 + k], triangles[i][6 + k]));
        return mins;
    }

    @Test
    void ranks_randomTriangles_areTheBvhsLeafOrder() {
        final SplittableRandom random = new SplittableRandom(3);
        final float[][] triangles = new float[3000][9];
        for (final float[] t : triangles)
            for (int k = 0; k < 9; k++)
                t[k] = (float) random.nextDouble(-10, 10);

        assertArrayEquals(bvhRanks(triangles), CourseBvhOrder.ranks(minimumPoints(triangles)));
    }

    @Test
    void ranks_coincidentAndGridTriangles_areTheBvhsLeafOrder() {
        // Equal minimum points: nodes that cannot be split, and splits exactly at a minimum.
        final float[][] triangles = new float[600][];
        for (int i = 0; i < triangles.length; i++) {
            final float x = i % 7, y = (i / 7) % 3, z = i < 300 ? 0 : i % 2;
            triangles[i] = new float[] { x, y, z, x + 1, y, z, x, y + 1, z + 0.5f };
        }

        assertArrayEquals(bvhRanks(triangles), CourseBvhOrder.ranks(minimumPoints(triangles)));
    }
}
