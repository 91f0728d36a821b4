package raytracer.engine;

import raytracer.accel.FlatBvh;
import raytracer.kernel.BoxKernel;
import raytracer.kernel.PlaneKernel;
import raytracer.kernel.SphereKernel;
import raytracer.kernel.TriangleKernel;
import raytracer.math.FloatError;

/**
 * A scene's shapes in flat arrays: triangles and spheres in the leaf order of one {@link FlatBvh},
 * planes aside, tested first so that their distance bounds the tree search. Immutable once built; searched through a per-thread
 * {@link Query}, which makes a search allocate nothing.
 *
 * <p><b>The tie rule.</b> The nearest hit wins; of hits at exactly the same distance, the one of
 * the earlier source wins, and within a source the earlier part (in the source's {@link PartOrder},
 * if it has one). That is the rule of the course's searches, which try objects in list order and
 * keep a hit only when it is nearer than the best so far, when sources are numbered in that order
 * ({@link ShapesBuilder}). It depends only on (distance, source, part), not on the order in which
 * a search meets the candidates, so any search that meets all of them gives the same answer.
 *
 * <p><b>Distances.</b> Shapes hit only at distances of at least {@link FloatError#MIN_HIT_DISTANCE},
 * as the project's shape classes do.
 */
public final class Shapes {

    /** Kinds of shapes, as {@link Query#kind()} reports them. */
    public static final int TRIANGLE = 0, SPHERE = 1, PLANE = 2;
    private static final int KIND_SHIFT = 30, INDEX_MASK = (1 << KIND_SHIFT) - 1;
    /** Floats per tree node (see {@link FlatBvh}). */
    private static final int NODE = FlatBvh.NODE;
    private static final int NONE = Query.NONE;

    /** Triangles in leaf order, 9 floats each, with their source and part number. */
    private final float[] triangles;
    private final int[] triangleSource, trianglePart;
    /** Spheres in leaf order (centre, radius). */
    private final float[] spheres;
    private final int[] sphereSource, spherePart;
    /** Planes (support point, normal). */
    private final float[] planes;
    private final int[] planeSource, planePart;
    /** Leaf entries: kind in the top bits, index into that kind's arrays below. */
    private final int[] items;
    private final float[] nodes;
    private final int nodeCount, depth;
    private final int sourceCount;
    /** Each kind's source and part arrays, indexed by the kind ({@link #TRIANGLE} …). */
    private final int[][] sourceOf, partOf;
    /** Per source, the order its parts win ties in; null: their numbering. */
    private final PartOrder[] partOrders;

    Shapes(final ShapesBuilder b, final FlatBvh bvh) {
        final int nt = b.triangleCount(), ns = b.sphereCount(), n = bvh == null ? 0 : bvh.order.length;
        triangles = new float[9 * nt];
        triangleSource = new int[nt];
        trianglePart = new int[nt];
        spheres = new float[4 * ns];
        sphereSource = new int[ns];
        spherePart = new int[ns];
        items = new int[n];
        // Each kind in leaf order, so that a leaf's shapes are neighbours in memory.
        int t = 0, s = 0;
        for (int i = 0; i < n; i++) {
            final int k = bvh.order[i];
            if (k < nt) {
                System.arraycopy(b.triangles(), 9 * k, triangles, 9 * t, 9);
                triangleSource[t] = b.triangleSource()[k];
                trianglePart[t] = b.trianglePart()[k];
                items[i] = item(TRIANGLE, t++);
            } else {
                System.arraycopy(b.spheres(), 4 * (k - nt), spheres, 4 * s, 4);
                sphereSource[s] = b.sphereSource()[k - nt];
                spherePart[s] = b.spherePart()[k - nt];
                items[i] = item(SPHERE, s++);
            }
        }
        planes = b.planes();
        planeSource = b.planeSource();
        planePart = b.planePart();
        nodeCount = bvh == null ? 0 : bvh.nodeCount;
        nodes = bvh == null ? new float[0] : bvh.nodes;
        depth = bvh == null ? 0 : bvh.depth;
        sourceCount = b.sources();
        partOrders = b.partOrders();
        sourceOf = new int[][] { triangleSource, sphereSource, planeSource };
        partOf = new int[][] { trianglePart, spherePart, planePart };
    }

    private static int item(final int kind, final int index) {
        return kind << KIND_SHIFT | index;
    }

    /** A query sized for this tree, for one thread. */
    public Query query() {
        return new Query(depth);
    }

    public int triangleCount() {
        return triangleSource.length;
    }

    public int sphereCount() {
        return sphereSource.length;
    }

    public int planeCount() {
        return planeSource.length;
    }

    public int sourceCount() {
        return sourceCount;
    }

    public int nodeCount() {
        return nodeCount;
    }

    public int depth() {
        return depth;
    }

    /** Whether some shape is outside the tree (a plane). */
    public boolean unbounded() {
        return planes.length > 0;
    }

    /** The box around the bounded shapes (min x, y, z, max x, y, z); empty (min > max) without any. */
    public float[] bounds() {
        if (nodeCount == 0)
            return new float[] { Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY,
                    Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY };
        final float[] b = new float[6];
        System.arraycopy(nodes, 0, b, 0, 6);
        return b;
    }

    /** Bytes held by the arrays (object headers aside). */
    public long bytes() {
        return 4L * (triangles.length + triangleSource.length + trianglePart.length + spheres.length
                + sphereSource.length + spherePart.length + planes.length + planeSource.length + planePart.length
                + items.length + nodes.length);
    }

    // What the found shape is; arguments are a query's kind and index.

    /** The source of shape index of the kind. */
    public int source(final int kind, final int index) {
        return sourceOf[kind][index];
    }

    /** The part number of shape index of the kind within its source. */
    public int part(final int kind, final int index) {
        return partOf[kind][index];
    }

    /** The vertices of the triangles, 9 floats each; triangle i starts at 9i. Read only. */
    public float[] triangleVertices() {
        return triangles;
    }

    /** The spheres, 4 floats each (centre, radius). Read only. */
    public float[] sphereData() {
        return spheres;
    }

    /** The planes, 6 floats each (support point, unit normal). Read only. */
    public float[] planeData() {
        return planes;
    }

    /** Whether a candidate at the best distance so far replaces the best (the tie rule above). */
    private boolean outranks(final Query q, final int kind, final int index) {
        if (q.kind == NONE)
            return true;
        final int s = source(kind, index), best = source(q.kind, q.index);
        if (s != best)
            return s < best;
        final PartOrder order = partOrders[s];
        return order == null ? part(kind, index) < part(q.kind, q.index)
                : order.rank(part(kind, index)) < order.rank(part(q.kind, q.index));
    }

    /** Records a candidate as the best so far. */
    private static void take(final Query q, final int kind, final int index, final float t) {
        q.kind = kind;
        q.index = index;
        q.t = t;
    }

    /**
     * Searches the nearest hit at a distance in [tmin, tmax] (see the tie rule above); afterwards
     * the query says what was found. Returns whether anything was.
     */
    public boolean nearest(final Query q, final float tmin, final float tmax) {
        search(q, tmin, tmax, false);
        return q.kind != NONE;
    }

    /** Whether anything is hit at a distance in [tmin, tmax]; stops at the first hit found. */
    public boolean any(final Query q, final float tmin, final float tmax) {
        search(q, tmin, tmax, true);
        return q.kind != NONE;
    }

    private void search(final Query q, final float tmin, float tmax, final boolean any) {
        q.kind = NONE;
        final TriangleKernel.PreparedRay r = q.ray;
        final float from = FloatError.hitTmin(tmin);
        for (int p = 0, i = 0; p < planes.length; p += 6, i++) {
            final float t = PlaneKernel.intersect(r.ox(), r.oy(), r.oz(), r.dx(), r.dy(), r.dz(), planes[p], planes[p + 1],
                    planes[p + 2], planes[p + 3], planes[p + 4], planes[p + 5], from, tmax);
            if (t < tmax || t == tmax && outranks(q, PLANE, i)) {
                take(q, PLANE, i, t);
                tmax = t;
                if (any)
                    return;
            }
        }
        if (nodeCount > 0)
            searchTree(q, from, tmax, any);
    }

    private float entry(final int node, final Query q, final float tmin, final float tmax) {
        return BoxKernel.entry(nodes, NODE * node, q.nx, q.ny, q.nz, q.ray.ox(), q.ray.oy(), q.ray.oz(), q.ix, q.iy, q.iz,
                tmin, tmax);
    }

    /** The tree part of {@link #search}. */
    private void searchTree(final Query q, final float tmin, float tmax, final boolean any) {
        final TriangleKernel.PreparedRay r = q.ray;
        final int[] stack = q.stack;
        final float[] entries = q.entries;
        final float[] out = q.out;
        if (entry(0, q, tmin, tmax) == BoxKernel.MISS)
            return;
        // Every node on the stack (and the current one) has a box the ray enters; children are tested
        // before they are visited, the nearer first, and a kept one is dropped once tmax passes it.
        // A node entered exactly at tmax is still visited: it may hold a tie that outranks the best.
        int top = 0;
        int node = 0;
        while (true) {
            final int c = Float.floatToRawIntBits(nodes[NODE * node + 6]);
            if (c >= 0) {
                final int first = node + 1;
                final float tFirst = entry(first, q, tmin, tmax);
                final float tSecond = entry(c, q, tmin, tmax);
                if (tFirst != BoxKernel.MISS) {
                    if (tSecond != BoxKernel.MISS) {
                        final boolean firstNearer = tFirst <= tSecond;
                        stack[top] = firstNearer ? c : first;
                        entries[top++] = firstNearer ? tSecond : tFirst;
                        node = firstNearer ? first : c;
                    } else {
                        node = first;
                    }
                    continue;
                }
                if (tSecond != BoxKernel.MISS) {
                    node = c;
                    continue;
                }
            } else {
                for (int i = -1 - c, end = i + Float.floatToRawIntBits(nodes[NODE * node + 7]); i < end; i++) {
                    final int item = items[i];
                    final int index = item & INDEX_MASK;
                    if (item >>> KIND_SHIFT == TRIANGLE) {
                        if (TriangleKernel.intersect(r, triangles, 9 * index, tmin, tmax, out)) {
                            final float t = out[TriangleKernel.T];
                            if (t < tmax || outranks(q, TRIANGLE, index)) {
                                take(q, TRIANGLE, index, t);
                                q.u = out[TriangleKernel.U];
                                q.v = out[TriangleKernel.V];
                                tmax = t;
                                if (any)
                                    return;
                            }
                        }
                    } else {
                        final int k = 4 * index;
                        final float t = SphereKernel.intersect(r.ox(), r.oy(), r.oz(), r.dx(), r.dy(), r.dz(), spheres[k],
                                spheres[k + 1], spheres[k + 2], spheres[k + 3], tmin, tmax);
                        if (t < tmax || t == tmax && outranks(q, SPHERE, index)) {
                            take(q, SPHERE, index, t);
                            tmax = t;
                            if (any)
                                return;
                        }
                    }
                }
            }
            do {
                if (top == 0)
                    return;
                node = stack[--top];
            } while (entries[top] > tmax);
        }
    }
}
