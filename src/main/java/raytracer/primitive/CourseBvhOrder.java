package raytracer.primitive;

import java.util.ArrayDeque;
import java.util.Deque;

import raytracer.engine.PartOrder;
import raytracer.geom.FlatPrimitive;
import raytracer.kernel.ShapeBounds;
import raytracer.mesh.TriangleMesh;

/**
 * How a whole mesh's triangles win ties: in the order the course's BVH of them tries them, the BVH
 * that OBJReader and {@code buildBVH} make of the same file. A model rendered as one mesh then
 * shows exactly what the course's way of holding it shows, even where a ray runs through an edge
 * that two of its triangles share. The order is worked out from the triangles' box minimum points,
 * with the course BVH's split rule (the one {@code raytracer.core.def.BVH} implements), the first
 * time two triangles of the mesh tie. It is computed here, not with the class path's {@code BVH}: that
 * may be a student's.
 */
public final class CourseBvhOrder {

    private CourseBvhOrder() {
    }

    /** The tie order of the primitive's parts, or null where their numbering is the order. */
    public static PartOrder of(final FlatPrimitive primitive) {
        return primitive instanceof MeshPrimitive
                ? new PartOrder(() -> ranks(minimumPoints(((MeshPrimitive) primitive).mesh())))
                : null;
    }

    /** Each triangle's box minimum point, as x, y, z per triangle: the course triangle's box ({@link ShapeBounds}). */
    private static float[] minimumPoints(final TriangleMesh mesh) {
        final float[] mins = new float[3 * mesh.triangleCount()];
        final float[] vertices = new float[9], box = new float[6];
        for (int t = 0; t < mesh.triangleCount(); t++) {
            mesh.vertices(t, vertices);
            ShapeBounds.triangle(vertices, 0, box, 0);
            System.arraycopy(box, 0, mins, 3 * t, 3);
        }
        return mins;
    }

    /**
     * The rank of each triangle in the order the course's BVH tries its leaves: a node of more than
     * four splits at the midpoint of its minimum points' range along the axis where that is largest
     * (the first of equal ones), those below the midpoint going first, unless one side would be
     * empty; children are searched first to second, a leaf's objects in the order they were added.
     */
    static int[] ranks(final float[] mins) {
        final int n = mins.length / 3;
        final int[] ranks = new int[n];
        final Deque<int[]> pending = new ArrayDeque<>();
        final int[] all = new int[n];
        for (int i = 0; i < n; i++)
            all[i] = i;
        pending.push(all);
        int next = 0;
        while (!pending.isEmpty()) {
            final int[] node = pending.pop();
            final int[][] halves = node.length > 4 ? split(node, mins) : null;
            if (halves == null) {
                for (final int t : node)
                    ranks[t] = next++;
            } else {
                pending.push(halves[1]);
                pending.push(halves[0]);
            }
        }
        return ranks;
    }

    /** The two halves of the node, or null where the split would leave one empty. */
    private static int[][] split(final int[] node, final float[] mins) {
        final float[] lo = { Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY };
        final float[] hi = { Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY };
        for (final int t : node)
            for (int k = 0; k < 3; k++) {
                lo[k] = Math.min(lo[k], mins[3 * t + k]);
                hi[k] = Math.max(hi[k], mins[3 * t + k]);
            }
        final float sx = hi[0] - lo[0], sy = hi[1] - lo[1], sz = hi[2] - lo[2];
        final int dim = sx >= sy && sx >= sz ? 0 : sy >= sz ? 1 : 2;
        final float pos = lo[dim] / 2 + hi[dim] / 2;
        int below = 0;
        for (final int t : node)
            if (mins[3 * t + dim] < pos)
                below++;
        if (below == 0 || below == node.length)
            return null;
        final int[] a = new int[below], b = new int[node.length - below];
        int i = 0, j = 0;
        for (final int t : node)
            if (mins[3 * t + dim] < pos)
                a[i++] = t;
            else
                b[j++] = t;
        return new int[][] { a, b };
    }
}
