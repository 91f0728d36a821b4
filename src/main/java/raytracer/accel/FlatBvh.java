package raytracer.accel;

import java.util.Arrays;

/**
 * A bounding volume hierarchy in flat arrays, built with the binned surface area heuristic (Wald,
 * "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007).
 *
 * <p>Nodes are stored in depth-first order, so an inner node's first child directly follows it.
 * Node i has the box {@code bounds[6i .. 6i+5]} (min x, y, z, max x, y, z). For an inner node,
 * {@code child[i]} is its second child and {@code info[i]} the split axis; for a leaf,
 * {@code child[i]} is −1 − (its first position in {@link #order}) and {@code info[i]} its item count.
 * The builder uses a work list, not recursion, so any input depth is safe.
 */
public final class FlatBvh {

    private static final int BINS = 16;
    /** Leaves never hold more items than this. */
    public static final int MAX_LEAF = 8;
    /** Relative cost of visiting a node against testing an item. */
    private static final float TRAVERSAL_COST = 1.5f;

    /** Item indices in leaf order. */
    public final int[] order;
    public final float[] bounds;
    public final int[] child;
    public final int[] info;
    /** The number of nodes. */
    public final int nodes;
    /** The depth of the deepest leaf (the root has depth 1). */
    public final int depth;

    private FlatBvh(final int[] order, final float[] bounds, final int[] child, final int[] info, final int nodes,
            final int depth) {
        this.order = order;
        this.bounds = bounds;
        this.child = child;
        this.info = info;
        this.nodes = nodes;
        this.depth = depth;
    }

    public boolean isLeaf(final int node) {
        return child[node] < 0;
    }

    /** The first position in {@link #order} of a leaf's items. */
    public int first(final int leaf) {
        return -1 - child[leaf];
    }

    /**
     * Builds the hierarchy over n items whose boxes are {@code boxes[6k .. 6k+5]} (min x, y, z,
     * max x, y, z) for item k.
     */
    public static FlatBvh build(final float[] boxes, final int n) {
        return new Builder(boxes, n).build();
    }

    private static final class Builder {
        private final float[] boxes;
        private final float[] centroids;
        private final int[] order;
        private float[] bounds;
        private int[] child, info;
        private int nodes;
        private int depth;
        private final float[] binBounds = new float[6 * BINS];
        private final int[] binCounts = new int[BINS];
        private final float[] rightArea = new float[BINS];
        private final int[] rightCount = new int[BINS];
        private final float[] box = new float[6];

        Builder(final float[] boxes, final int n) {
            this.boxes = boxes;
            this.centroids = new float[3 * n];
            this.order = new int[n];
            for (int k = 0; k < n; k++) {
                order[k] = k;
                for (int a = 0; a < 3; a++)
                    centroids[3 * k + a] = boxes[6 * k + a] * 0.5f + boxes[6 * k + 3 + a] * 0.5f;
            }
            final int capacity = Math.max(1, 2 * n / 3 + 1);
            bounds = new float[6 * capacity];
            child = new int[capacity];
            info = new int[capacity];
        }

        FlatBvh build() {
            // Tasks: start, end, depth, and the parent whose second-child link awaits this node (−1: none).
            int[] tasks = new int[4 * 64];
            int top = 0;
            tasks[top++] = 0;
            tasks[top++] = order.length;
            tasks[top++] = 1;
            tasks[top++] = -1;
            while (top > 0) {
                final int parent = tasks[--top], level = tasks[--top], end = tasks[--top], start = tasks[--top];
                final int node = newNode();
                if (parent >= 0)
                    child[parent] = node;
                depth = Math.max(depth, level);
                enclose(start, end, node);
                final int mid = split(start, end, node);
                if (mid < 0) {
                    child[node] = -1 - start;
                    info[node] = end - start;
                    continue;
                }
                if (top + 8 > tasks.length)
                    tasks = Arrays.copyOf(tasks, 2 * tasks.length);
                // The second child is pushed first, so the first is built next and follows its parent.
                tasks[top++] = mid;
                tasks[top++] = end;
                tasks[top++] = level + 1;
                tasks[top++] = node;
                tasks[top++] = start;
                tasks[top++] = mid;
                tasks[top++] = level + 1;
                tasks[top++] = -1;
            }
            return new FlatBvh(order, Arrays.copyOf(bounds, 6 * nodes), Arrays.copyOf(child, nodes),
                    Arrays.copyOf(info, nodes), nodes, depth);
        }

        private int newNode() {
            if (nodes == child.length) {
                bounds = Arrays.copyOf(bounds, 12 * nodes);
                child = Arrays.copyOf(child, 2 * nodes);
                info = Arrays.copyOf(info, 2 * nodes);
            }
            return nodes++;
        }

        private void enclose(final int start, final int end, final int node) {
            final int b = 6 * node;
            for (int a = 0; a < 3; a++) {
                bounds[b + a] = Float.POSITIVE_INFINITY;
                bounds[b + 3 + a] = Float.NEGATIVE_INFINITY;
            }
            for (int i = start; i < end; i++) {
                final int k = 6 * order[i];
                for (int a = 0; a < 3; a++) {
                    bounds[b + a] = Math.min(bounds[b + a], boxes[k + a]);
                    bounds[b + 3 + a] = Math.max(bounds[b + 3 + a], boxes[k + 3 + a]);
                }
            }
        }

        /**
         * Partitions order[start, end) at the best binned SAH plane and sets the node's axis; returns
         * the partition point, or −1 if the node should stay a leaf.
         */
        private int split(final int start, final int end, final int node) {
            final int count = end - start;
            if (count <= 1)
                return -1;
            float cmin0 = Float.POSITIVE_INFINITY, cmin1 = cmin0, cmin2 = cmin0;
            float cmax0 = Float.NEGATIVE_INFINITY, cmax1 = cmax0, cmax2 = cmax0;
            for (int i = start; i < end; i++) {
                final int c = 3 * order[i];
                cmin0 = Math.min(cmin0, centroids[c]);
                cmax0 = Math.max(cmax0, centroids[c]);
                cmin1 = Math.min(cmin1, centroids[c + 1]);
                cmax1 = Math.max(cmax1, centroids[c + 1]);
                cmin2 = Math.min(cmin2, centroids[c + 2]);
                cmax2 = Math.max(cmax2, centroids[c + 2]);
            }
            final float e0 = cmax0 - cmin0, e1 = cmax1 - cmin1, e2 = cmax2 - cmin2;
            final int axis = e0 >= e1 && e0 >= e2 ? 0 : e1 >= e2 ? 1 : 2;
            final float lo = axis == 0 ? cmin0 : axis == 1 ? cmin1 : cmin2;
            final float extent = axis == 0 ? e0 : axis == 1 ? e1 : e2;
            info[node] = axis;
            if (!(extent > 0) || !Float.isFinite(extent)) {
                // All centroids coincide (or are unusable): split by count if the leaf would be too big.
                return count <= MAX_LEAF ? -1 : start + count / 2;
            }
            final float scale = BINS / extent;
            Arrays.fill(binCounts, 0);
            for (int b = 0; b < BINS; b++)
                empty(binBounds, 6 * b);
            for (int i = start; i < end; i++) {
                final int k = order[i];
                final int b = bin(centroids[3 * k + axis], lo, scale);
                binCounts[b]++;
                grow(binBounds, 6 * b, boxes, 6 * k);
            }
            // Sweep from the right to know each plane's right side, then from the left to choose.
            empty(box, 0);
            int n = 0;
            for (int b = BINS - 1; b > 0; b--) {
                grow(box, 0, binBounds, 6 * b);
                n += binCounts[b];
                rightArea[b] = area(box, 0);
                rightCount[b] = n;
            }
            empty(box, 0);
            n = 0;
            float bestCost = Float.POSITIVE_INFINITY;
            int bestPlane = -1;
            for (int b = 0; b < BINS - 1; b++) {
                grow(box, 0, binBounds, 6 * b);
                n += binCounts[b];
                if (n == 0 || rightCount[b + 1] == 0)
                    continue;
                final float cost = area(box, 0) * n + rightArea[b + 1] * rightCount[b + 1];
                if (cost < bestCost) {
                    bestCost = cost;
                    bestPlane = b + 1;
                }
            }
            final float parentArea = area(bounds, 6 * node);
            final float splitCost = TRAVERSAL_COST + (parentArea > 0 ? bestCost / parentArea : 1);
            if (bestPlane < 0 || (count <= MAX_LEAF && splitCost >= count))
                return count <= MAX_LEAF ? -1 : start + count / 2;
            int i = start, j = end - 1;
            while (i <= j) {
                if (bin(centroids[3 * order[i] + axis], lo, scale) < bestPlane) {
                    i++;
                } else {
                    final int swap = order[i];
                    order[i] = order[j];
                    order[j--] = swap;
                }
            }
            return i == start || i == end ? start + count / 2 : i;
        }

        private static int bin(final float c, final float lo, final float scale) {
            return Math.min(BINS - 1, Math.max(0, (int) ((c - lo) * scale)));
        }

        private static void empty(final float[] b, final int at) {
            for (int a = 0; a < 3; a++) {
                b[at + a] = Float.POSITIVE_INFINITY;
                b[at + 3 + a] = Float.NEGATIVE_INFINITY;
            }
        }

        private static void grow(final float[] b, final int at, final float[] src, final int from) {
            for (int a = 0; a < 3; a++) {
                b[at + a] = Math.min(b[at + a], src[from + a]);
                b[at + 3 + a] = Math.max(b[at + 3 + a], src[from + 3 + a]);
            }
        }

        private static float area(final float[] b, final int at) {
            final float x = b[at + 3] - b[at], y = b[at + 4] - b[at + 1], z = b[at + 5] - b[at + 2];
            return x > 0 || y > 0 || z > 0 ? Math.max(0, x) * Math.max(0, y) + Math.max(0, y) * Math.max(0, z)
                    + Math.max(0, z) * Math.max(0, x) : 0;
        }
    }
}
