package raytracer.engine;

import raytracer.accel.FlatBvh;
import raytracer.kernel.BoxKernel;
import raytracer.kernel.PlaneKernel;
import raytracer.kernel.SphereKernel;
import raytracer.kernel.TriangleKernel;
import raytracer.math.FloatError;

/**
 * A scene's shapes in flat arrays: triangles and spheres in the leaf order of one {@link FlatBvh},
 * planes aside, tested first so that their distance bounds the search. Rays from a camera or towards
 * a light may search {@link RadialBins} of the bounded shapes instead of the tree. Immutable once
 * built; searched through a per-thread {@link Query}, which makes a search allocate nothing.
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
    /** Scenes of more bounded shapes than this are searched through the tree alone. */
    private static final int MAX_BINNED = 300_000;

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
        return new Query(depth, planeSource.length);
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
        search(q, tmin, tmax, false, null);
        return q.kind != NONE;
    }

    /** Whether anything is hit at a distance in [tmin, tmax]; stops at the first hit found. */
    public boolean any(final Query q, final float tmin, final float tmax) {
        search(q, tmin, tmax, true, null);
        return q.kind != NONE;
    }

    /** {@link #nearest}, through bins around the ray's origin where it starts at their centre. */
    boolean nearest(final Query q, final float tmin, final float tmax, final RadialBins bins) {
        search(q, tmin, tmax, false, bins);
        return q.kind != NONE;
    }

    /** {@link #any}, through bins around the point the ray runs towards (its light) where they serve. */
    boolean any(final Query q, final float tmin, final float tmax, final RadialBins bins) {
        search(q, tmin, tmax, true, bins);
        return q.kind != NONE;
    }

    /**
     * The bounded shapes binned around the point c (see {@link RadialBins}), for rays from it or
     * towards it; null where bins do not serve there.
     */
    RadialBins binsAround(final float cx, final float cy, final float cz) {
        // Binning a million triangles takes longer than most renders of them gain.
        if (items.length > MAX_BINNED)
            return null;
        final float[] boxes = new float[6 * items.length], corners = new float[9 * items.length];
        for (int i = 0; i < items.length; i++) {
            final int index = items[i] & INDEX_MASK;
            corners[9 * i] = Float.NaN;
            if (items[i] >>> KIND_SHIFT == TRIANGLE) {
                final int v = 9 * index;
                System.arraycopy(triangles, v, corners, 9 * i, 9);
                for (int axis = 0; axis < 3; axis++) {
                    final float p = triangles[v + axis], q = triangles[v + 3 + axis], r = triangles[v + 6 + axis];
                    boxes[6 * i + axis] = Math.min(p, Math.min(q, r));
                    boxes[6 * i + 3 + axis] = Math.max(p, Math.max(q, r));
                }
            } else {
                final int k = 4 * index;
                final float radius = spheres[k + 3];
                for (int axis = 0; axis < 3; axis++) {
                    // Rounded outwards: the box holds the whole sphere.
                    boxes[6 * i + axis] = Math.nextDown(spheres[k + axis] - radius);
                    boxes[6 * i + 3 + axis] = Math.nextUp(spheres[k + axis] + radius);
                }
            }
        }
        return RadialBins.build(cx, cy, cz, items, boxes, corners);
    }

    private void search(final Query q, final float tmin, float tmax, final boolean any, final RadialBins bins) {
        q.kind = NONE;
        final TriangleKernel.PreparedRay r = q.ray;
        final float from = FloatError.hitTmin(tmin);
        final double[] heights = q.planeHeights;
        if (Float.floatToRawIntBits(r.ox()) != q.heightsX || Float.floatToRawIntBits(r.oy()) != q.heightsY
                || Float.floatToRawIntBits(r.oz()) != q.heightsZ || !q.haveHeights) {
            // Rays from one origin (the camera's) share the planes' heights above it.
            for (int p = 0, i = 0; p < planes.length; p += 6, i++)
                heights[i] = PlaneKernel.height(r.ox(), r.oy(), r.oz(), planes[p], planes[p + 1], planes[p + 2],
                        planes[p + 3], planes[p + 4], planes[p + 5]);
            q.heightsX = Float.floatToRawIntBits(r.ox());
            q.heightsY = Float.floatToRawIntBits(r.oy());
            q.heightsZ = Float.floatToRawIntBits(r.oz());
            q.haveHeights = true;
        }
        for (int p = 0, i = 0; p < planes.length; p += 6, i++) {
            final float t = PlaneKernel.intersect(r.dx(), r.dy(), r.dz(), planes[p + 3], planes[p + 4], planes[p + 5],
                    heights[i], from, tmax);
            if (t < tmax || t == tmax && outranks(q, PLANE, i)) {
                take(q, PLANE, i, t);
                tmax = t;
                if (any)
                    return;
            }
        }
        if (nodeCount == 0)
            return;
        if (bins != null && !any && bins.startsAtCentre(r.ox(), r.oy(), r.oz()))
            searchFromCentre(q, bins, from, tmax);
        else if (bins == null || !any || !searchTowards(q, bins, from, tmax))
            searchTree(q, from, tmax, any);
    }

    /** The nearest hit of a ray from the bins' centre: their everywhere shapes, then its cell's. */
    private void searchFromCentre(final Query q, final RadialBins bins, final float tmin, float tmax) {
        for (final int item : bins.everywhere())
            tmax = test(q, item, tmin, tmax);
        final int cell = bins.cellOf(q.ray.dx(), q.ray.dy(), q.ray.dz());
        if (cell < 0)
            return;
        // Ascending lower bounds: a shape whose bound passes tmax cannot be hit at tmax or nearer.
        for (int e = bins.cellStart(cell), end = bins.cellStart(cell + 1); e < end && bins.lowerBound(e) <= tmax; e++)
            tmax = test(q, bins.entry(e), tmin, tmax);
    }

    /**
     * Whether any shape is hit by a ray towards the bins' centre, through the cells it runs across;
     * false (nothing decided) where those are too many: the tree must then be searched.
     */
    private boolean searchTowards(final Query q, final RadialBins bins, final float tmin, final float tmax) {
        final TriangleKernel.PreparedRay r = q.ray;
        final int[] range = q.cells;
        final double farthest = bins.cellsTowards(r.ox(), r.oy(), r.oz(), r.dx(), r.dy(), r.dz(), tmax, range);
        if (Double.isNaN(farthest))
            return false;
        for (final int item : bins.everywhere()) {
            test(q, item, tmin, tmax);
            if (q.kind != NONE)
                return true;
        }
        if (farthest < 0)
            return true;
        final int columns = bins.columns();
        for (int row = range[2]; row <= range[3]; row++)
            for (int column = range[0]; column <= range[1]; column++) {
                final int cell = row * columns + column;
                for (int e = bins.cellStart(cell), end = bins.cellStart(cell + 1); e < end
                        && bins.lowerBound(e) <= farthest; e++) {
                    test(q, bins.entry(e), tmin, tmax);
                    if (q.kind != NONE)
                        return true;
                }
            }
        return true;
    }

    /** Tests one leaf entry; returns the new tmax (the entry's distance if it became the best). */
    private float test(final Query q, final int item, final float tmin, final float tmax) {
        final int index = item & INDEX_MASK;
        if (item >>> KIND_SHIFT == TRIANGLE) {
            if (Query.COUNTING)
                q.triangleTests++;
            final float[] out = q.out;
            if (TriangleKernel.intersect(q.ray, triangles, 9 * index, tmin, tmax, out)) {
                final float t = out[TriangleKernel.T];
                if (t < tmax || outranks(q, TRIANGLE, index)) {
                    take(q, TRIANGLE, index, t);
                    q.u = out[TriangleKernel.U];
                    q.v = out[TriangleKernel.V];
                    return t;
                }
            }
            return tmax;
        }
        final TriangleKernel.PreparedRay r = q.ray;
        final int k = 4 * index;
        final float t = SphereKernel.intersect(r.ox(), r.oy(), r.oz(), r.dx(), r.dy(), r.dz(), spheres[k], spheres[k + 1],
                spheres[k + 2], spheres[k + 3], tmin, tmax);
        if (t < tmax || t == tmax && outranks(q, SPHERE, index)) {
            take(q, SPHERE, index, t);
            return t;
        }
        return tmax;
    }

    private float entry(final int node, final Query q, final float tmin, final float tmax) {
        if (Query.COUNTING)
            q.boxTests++;
        return BoxKernel.entry(nodes, NODE * node, q.nx, q.ny, q.nz, q.ray.ox(), q.ray.oy(), q.ray.oz(), q.ix, q.iy, q.iz,
                tmin, tmax);
    }

    /** The tree part of {@link #search}. */
    private void searchTree(final Query q, final float tmin, float tmax, final boolean any) {
        final int[] stack = q.stack;
        final float[] entries = q.entries;
        q.boxSetup();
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
                    tmax = test(q, items[i], tmin, tmax);
                    if (any && q.kind != NONE)
                        return;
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
