package raytracer.engine;

import java.util.Arrays;

import raytracer.accel.FlatBvh;
import raytracer.accel.RadialBins;
import raytracer.kernel.BoxKernel;
import raytracer.kernel.PlaneKernel;
import raytracer.kernel.SphereKernel;
import raytracer.kernel.TriangleKernel;
import raytracer.math.FloatError;
import raytracer.math.ONB;
import raytracer.math.Vec3;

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

    private static final Kind[] KINDS = Kind.values();
    /** A leaf entry: kind (its ordinal) in the top bits, index into that kind's arrays below. */
    private static final int KIND_SHIFT = 30, INDEX_MASK = (1 << KIND_SHIFT) - 1;
    static {
        if (KINDS.length > 1 << (32 - KIND_SHIFT))
            throw new ExceptionInInitializerError(KINDS.length + " kinds do not fit a leaf entry's kind bits");
    }
    /** Floats per tree node (see {@link FlatBvh}). */
    private static final int NODE = FlatBvh.NODE;
    /** Scenes of more bounded shapes than this are searched through the tree alone. */
    private static final int MAX_BINNED = 300_000;

    /**
     * Per kind (by ordinal): its shapes' floats ({@link Kind#floats} each), the bounded kinds' in
     * leaf order, so that a leaf's shapes are neighbours in memory; and each shape's source and part.
     */
    private final float[][] data;
    private final int[][] sourceOf, partOf;
    /** The triangles', spheres' and planes' arrays of {@link #data}, as the search reads them. */
    private final float[] triangles, spheres, planes;
    /** Per plane: the texture axes u and v of {@code ONB.fromW(normal)}, as the course's plane has them. */
    private final float[] planeAxes;
    /** Leaf entries: kind and index (see {@link #KIND_SHIFT}). */
    private final int[] items;
    private final float[] nodes;
    private final int nodeCount, depth;
    private final int sourceCount;
    /** Per source, the order its parts win ties in; null: their numbering. */
    private final PartOrder[] partOrders;

    Shapes(final ShapesBuilder b, final FlatBvh bvh) {
        final int n = bvh == null ? 0 : bvh.order.length;
        data = new float[KINDS.length][];
        sourceOf = new int[KINDS.length][];
        partOf = new int[KINDS.length][];
        for (final Kind k : KINDS) {
            final int count = b.count(k);
            // The search tests the planes apart from the tree; an unbounded kind of another shape it would miss.
            if (!k.bounded && k != Kind.PLANE && count > 0)
                throw new IllegalStateException(
                        count + " shapes of kind " + k + ", unbounded: only planes are searched apart from the tree");
            data[k.ordinal()] = k.bounded ? new float[k.floats * count] : Arrays.copyOf(b.data(k), k.floats * count);
            sourceOf[k.ordinal()] = k.bounded ? new int[count] : Arrays.copyOf(b.source(k), count);
            partOf[k.ordinal()] = k.bounded ? new int[count] : Arrays.copyOf(b.part(k), count);
        }
        // The tree numbers the bounded kinds' shapes one kind after the other, as the builder boxed them.
        items = new int[n];
        final int[] placed = new int[KINDS.length];
        for (int i = 0; i < n; i++) {
            int k = bvh.order[i];
            Kind of = null;
            for (final Kind kind : KINDS)
                if (kind.bounded) {
                    if (k < b.count(kind)) {
                        of = kind;
                        break;
                    }
                    k -= b.count(kind);
                }
            final int kind = of.ordinal(), at = placed[kind]++;
            System.arraycopy(b.data(of), of.floats * k, data[kind], of.floats * at, of.floats);
            sourceOf[kind][at] = b.source(of)[k];
            partOf[kind][at] = b.part(of)[k];
            items[i] = kind << KIND_SHIFT | at;
        }
        triangles = data(Kind.TRIANGLE);
        spheres = data(Kind.SPHERE);
        planes = data(Kind.PLANE);
        planeAxes = planeAxes(planes);
        nodeCount = bvh == null ? 0 : bvh.nodeCount;
        nodes = bvh == null ? new float[0] : bvh.nodes;
        depth = bvh == null ? 0 : bvh.depth;
        sourceCount = b.sources();
        partOrders = b.partOrders();
    }

    /** The planes' texture axes, u then v per plane, from their normals. */
    private static float[] planeAxes(final float[] planes) {
        final float[] axes = new float[planes.length];
        for (int i = 0; i < planes.length; i += 6) {
            final ONB basis = ONB.fromW(new Vec3(planes[i + 3], planes[i + 4], planes[i + 5]));
            for (int k = 0; k < 3; k++) {
                axes[i + k] = basis.u().get(k);
                axes[i + 3 + k] = basis.v().get(k);
            }
        }
        return axes;
    }

    /** A query sized for this tree, for one thread. */
    public Query query() {
        return new Query(depth, count(Kind.PLANE));
    }

    /** The number of shapes of the kind. */
    public int count(final Kind kind) {
        return sourceOf[kind.ordinal()].length;
    }

    public int triangleCount() {
        return count(Kind.TRIANGLE);
    }

    public int sphereCount() {
        return count(Kind.SPHERE);
    }

    public int planeCount() {
        return count(Kind.PLANE);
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
        for (final Kind k : KINDS)
            if (!k.bounded && count(k) > 0)
                return true;
        return false;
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
        long bytes = 4L * (planeAxes.length + items.length + nodes.length);
        for (final Kind k : KINDS)
            bytes += 4L * (data[k.ordinal()].length + 2 * count(k));
        return bytes;
    }

    // What the found shape is; arguments are a query's kind and index.

    /** The source of shape index of the kind. */
    public int source(final Kind kind, final int index) {
        return sourceOf[kind.ordinal()][index];
    }

    /** The part number of shape index of the kind within its source. */
    public int part(final Kind kind, final int index) {
        return partOf[kind.ordinal()][index];
    }

    /**
     * The shapes of the kind, {@link Kind#floats} each, shape i from floats · i: a triangle's vertices,
     * a sphere's centre and radius, a plane's support point and unit normal. Read only.
     */
    public float[] data(final Kind kind) {
        return data[kind.ordinal()];
    }

    /** Per plane, 6 floats from 6i: its texture axes u and v. Read only. */
    float[] planeAxes() {
        return planeAxes;
    }

    /** Whether a candidate at the best distance so far replaces the best (the tie rule above). */
    private boolean outranks(final Query q, final Kind kind, final int index) {
        if (q.kind == null)
            return true;
        final int s = source(kind, index), best = source(q.kind, q.index);
        if (s != best)
            return s < best;
        final PartOrder order = partOrders[s];
        return order == null ? part(kind, index) < part(q.kind, q.index)
                : order.rank(part(kind, index)) < order.rank(part(q.kind, q.index));
    }

    /** Records a candidate as the best so far. */
    private static void take(final Query q, final Kind kind, final int index, final float t) {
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
        return q.kind != null;
    }

    /** Whether anything is hit at a distance in [tmin, tmax]; stops at the first hit found. */
    public boolean any(final Query q, final float tmin, final float tmax) {
        search(q, tmin, tmax, true, null);
        return q.kind != null;
    }

    /** {@link #nearest}, through bins around the ray's origin where it starts at their centre. */
    boolean nearest(final Query q, final float tmin, final float tmax, final RadialBins bins) {
        search(q, tmin, tmax, false, bins);
        return q.kind != null;
    }

    /** {@link #any}, through bins around the point the ray runs towards (its light) where they serve. */
    boolean any(final Query q, final float tmin, final float tmax, final RadialBins bins) {
        search(q, tmin, tmax, true, bins);
        return q.kind != null;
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
            final Kind kind = KINDS[items[i] >>> KIND_SHIFT];
            final int at = kind.floats * (items[i] & INDEX_MASK);
            kind.box(data[kind.ordinal()], at, boxes, 6 * i);
            kind.corners(data[kind.ordinal()], at, corners, 9 * i);
        }
        return RadialBins.build(cx, cy, cz, items, boxes, corners);
    }

    private void search(final Query q, final float tmin, float tmax, final boolean any, final RadialBins bins) {
        q.kind = null;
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
            if (t < tmax || t == tmax && outranks(q, Kind.PLANE, i)) {
                take(q, Kind.PLANE, i, t);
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
            if (q.kind != null)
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
                    if (q.kind != null)
                        return true;
                }
            }
        return true;
    }

    /** Tests one leaf entry; returns the new tmax (the entry's distance if it became the best). */
    private float test(final Query q, final int item, final float tmin, final float tmax) {
        final int index = item & INDEX_MASK;
        return switch (KINDS[item >>> KIND_SHIFT]) {
            case TRIANGLE -> testTriangle(q, index, tmin, tmax);
            case SPHERE -> testSphere(q, index, tmin, tmax);
            case PLANE -> throw new IllegalStateException("plane " + index + " in the tree: planes are searched apart");
        };
    }

    private float testTriangle(final Query q, final int index, final float tmin, final float tmax) {
        if (Query.COUNTING)
            q.triangleTests++;
        final float[] out = q.out;
        if (TriangleKernel.intersect(q.ray, triangles, 9 * index, tmin, tmax, out)) {
            final float t = out[TriangleKernel.T];
            if (t < tmax || outranks(q, Kind.TRIANGLE, index)) {
                take(q, Kind.TRIANGLE, index, t);
                q.u = out[TriangleKernel.U];
                q.v = out[TriangleKernel.V];
                return t;
            }
        }
        return tmax;
    }

    private float testSphere(final Query q, final int index, final float tmin, final float tmax) {
        final TriangleKernel.PreparedRay r = q.ray;
        final int k = 4 * index;
        final float t = SphereKernel.intersect(r.ox(), r.oy(), r.oz(), r.dx(), r.dy(), r.dz(), spheres[k], spheres[k + 1],
                spheres[k + 2], spheres[k + 3], tmin, tmax);
        if (t < tmax || t == tmax && outranks(q, Kind.SPHERE, index)) {
            take(q, Kind.SPHERE, index, t);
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
                    if (any && q.kind != null)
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
