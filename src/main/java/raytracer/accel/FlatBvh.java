package raytracer.accel;

import java.util.Arrays;

/**
 * A bounding volume hierarchy in one flat array, in the layout a traversal reads. Up to
 * {@link #MORTON_ITEMS} items it is built with the binned surface area heuristic (Wald, "On fast
 * Construction of SAH-based Bounding Volume Hierarchies", 2007); from there on, where the build
 * would take longer than rendering, from the Morton codes of the items' centres (Lauterbach et al.,
 * "Fast BVH Construction on GPUs", 2009), in time linear in the items.
 *
 * <p>Nodes are stored in depth-first order, so an inner node's first child directly follows it.
 * Node i takes {@link #NODE} floats from {@code nodes[NODE·i]}: its box (min x, y, z, max x, y,
 * z), then two ints as float bits: for an inner node its second child and the split axis, for a
 * leaf −1 − (its first position in {@link #order}) and its item count. At an inner node a traversal
 * reads the second child's index and then tests both children's boxes: the first child's directly
 * after the node in memory, the second child's where its subtree starts, usually elsewhere. The
 * builders use work lists, not recursion, so any depth is safe.
 */
public final class FlatBvh {

    /** Floats per node. */
    public static final int NODE = 8;
    /** From this many items on, the tree is built from Morton codes. */
    public static final int MORTON_ITEMS = 200_000;

    private static final int BINS = 16;
    /** Leaves never hold more items than this. */
    public static final int MAX_LEAF = 8;
    /** From this many items on, the two halves of the root are built on two threads. */
    private static final int PARALLEL_ITEMS = 100_000;
    /** Relative cost of visiting a node against testing an item. */
    private static final float TRAVERSAL_COST = 3f;

    /** Item indices in leaf order. */
    public final int[] order;
    /** The nodes, {@link #NODE} floats each (see above). */
    public final float[] nodes;
    /** The number of nodes. */
    public final int nodeCount;
    /** The depth of the deepest leaf (the root has depth 1). */
    public final int depth;

    FlatBvh(final int[] order, final float[] nodes, final int depth) {
        this.order = order;
        this.nodes = nodes;
        this.nodeCount = nodes.length / NODE;
        this.depth = depth;
    }

    private int word(final int node, final int k) {
        return Float.floatToRawIntBits(nodes[NODE * node + 6 + k]);
    }

    public boolean isLeaf(final int node) {
        return word(node, 0) < 0;
    }

    /** An inner node's second child (its first is node + 1). */
    public int secondChild(final int node) {
        return word(node, 0);
    }

    /** The first position in {@link #order} of a leaf's items. */
    public int first(final int leaf) {
        return -1 - word(leaf, 0);
    }

    /** The number of a leaf's items. */
    public int count(final int leaf) {
        return word(leaf, 1);
    }

    /** Coordinate k of the node's box: 0–2 its minimum, 3–5 its maximum. */
    public float bound(final int node, final int k) {
        return nodes[NODE * node + k];
    }

    /**
     * Builds the hierarchy over n items whose boxes are {@code boxes[6k .. 6k+5]} (min x, y, z,
     * max x, y, z) for item k.
     */
    public static FlatBvh build(final float[] boxes, final int n) {
        return n >= MORTON_ITEMS ? MortonBuilder.build(boxes, n) : new Builder(boxes, n).build();
    }

    private static final class Builder {
        /** Per task: start, end, depth, parent awaiting its second-child link (−1: none). */
        private static final int TASK_INTS = 4;
        /** Per task: the items' box and their centroids' box (min x, y, z, max x, y, z each). */
        private static final int TASK_FLOATS = 12;

        private final float[] boxes;
        private final float[] centroids;
        private final int[] order;
        private float[] bounds;
        private int[] child, info;
        private int nodes;
        private int depth;
        private int[] taskInts = new int[TASK_INTS * 64];
        private float[] taskFloats = new float[TASK_FLOATS * 64];
        private int tasks;
        private final float[] binBounds = new float[6 * BINS];
        private final float[] binCentroids = new float[6 * BINS];
        private final int[] binCounts = new int[BINS];
        private final float[] rightArea = new float[BINS];
        private final int[] rightCount = new int[BINS];
        private final float[] box = new float[6];
        /** The two children's boxes and centroid boxes, as a split leaves them. */
        private final float[] firstFloats = new float[TASK_FLOATS], secondFloats = new float[TASK_FLOATS];

        /**
         * The boxes and centroids are copied and moved along with order[] as ranges are partitioned, so
         * every pass over a range reads memory in sequence.
         */
        Builder(final float[] boxes, final int n) {
            this.boxes = Arrays.copyOf(boxes, 6 * n);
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

        /** A builder for a part of the same items, sharing their arrays; it has nodes of its own. */
        private Builder(final Builder shared) {
            this.boxes = shared.boxes;
            this.centroids = shared.centroids;
            this.order = shared.order;
            bounds = new float[6 * 1024];
            child = new int[1024];
            info = new int[1024];
        }

        FlatBvh build() {
            measure(0, order.length, firstFloats);
            push(0, order.length, 1, -1, firstFloats);
            step();
            if (order.length >= PARALLEL_ITEMS && tasks == 2 && Runtime.getRuntime().availableProcessors() > 1) {
                // The root was split: the second half is built on another thread, into nodes of its own
                // that are appended afterwards. The halves share the item arrays but not their ranges.
                final Builder helper = new Builder(this);
                helper.take(this, 0);
                System.arraycopy(taskInts, TASK_INTS, taskInts, 0, TASK_INTS);
                System.arraycopy(taskFloats, TASK_FLOATS, taskFloats, 0, TASK_FLOATS);
                tasks = 1;
                final Thread second = new Thread(helper::run, "bvh-build");
                second.start();
                run();
                try {
                    second.join();
                } catch (final InterruptedException e) {
                    Thread.currentThread().interrupt();
                    helper.run();
                }
                append(helper);
            } else {
                run();
            }
            final float[] packed = new float[NODE * nodes];
            for (int i = 0; i < nodes; i++) {
                System.arraycopy(bounds, 6 * i, packed, NODE * i, 6);
                packed[NODE * i + 6] = Float.intBitsToFloat(child[i]);
                packed[NODE * i + 7] = Float.intBitsToFloat(info[i]);
            }
            return new FlatBvh(order, packed, depth);
        }

        /** Takes task k of another builder as this builder's only task, as its root. */
        private void take(final Builder from, final int k) {
            push(from.taskInts[TASK_INTS * k], from.taskInts[TASK_INTS * k + 1], from.taskInts[TASK_INTS * k + 2], -1,
                    Arrays.copyOfRange(from.taskFloats, TASK_FLOATS * k, TASK_FLOATS * (k + 1)));
        }

        /** Appends the helper's nodes; the root's second child is the helper's root. */
        private void append(final Builder helper) {
            final int offset = nodes;
            for (int i = 0; i < helper.nodes; i++) {
                final int node = newNode();
                System.arraycopy(helper.bounds, 6 * i, bounds, 6 * node, 6);
                child[node] = helper.child[i] < 0 ? helper.child[i] : helper.child[i] + offset;
                info[node] = helper.info[i];
            }
            child[0] = offset;
            depth = Math.max(depth, helper.depth);
        }

        private void run() {
            while (tasks > 0)
                step();
        }

        /** Builds the node of the task on top: a leaf, or a split whose two halves become tasks. */
        private void step() {
            tasks--;
            final int ti = TASK_INTS * tasks, tf = TASK_FLOATS * tasks;
            final int start = taskInts[ti], end = taskInts[ti + 1], level = taskInts[ti + 2], parent = taskInts[ti + 3];
            final int node = newNode();
            if (parent >= 0)
                child[parent] = node;
            depth = Math.max(depth, level);
            System.arraycopy(taskFloats, tf, bounds, 6 * node, 6);
            final int mid = split(start, end, node, tf);
            if (mid < 0) {
                child[node] = -1 - start;
                info[node] = end - start;
                return;
            }
            // The second child is pushed first, so the first is built next and follows its parent.
            push(mid, end, level + 1, node, secondFloats);
            push(start, mid, level + 1, -1, firstFloats);
        }

        private void push(final int start, final int end, final int level, final int parent, final float[] floats) {
            if (TASK_INTS * (tasks + 1) > taskInts.length) {
                taskInts = Arrays.copyOf(taskInts, 2 * taskInts.length);
                taskFloats = Arrays.copyOf(taskFloats, 2 * taskFloats.length);
            }
            final int ti = TASK_INTS * tasks;
            taskInts[ti] = start;
            taskInts[ti + 1] = end;
            taskInts[ti + 2] = level;
            taskInts[ti + 3] = parent;
            System.arraycopy(floats, 0, taskFloats, TASK_FLOATS * tasks, TASK_FLOATS);
            tasks++;
        }

        private int newNode() {
            if (nodes == child.length) {
                bounds = Arrays.copyOf(bounds, 12 * nodes);
                child = Arrays.copyOf(child, 2 * nodes);
                info = Arrays.copyOf(info, 2 * nodes);
            }
            return nodes++;
        }

        /** The box and the centroid box of order[start, end), into f. */
        private void measure(final int start, final int end, final float[] f) {
            empty(f, 0);
            empty(f, 6);
            for (int i = start; i < end; i++) {
                grow(f, 0, boxes, 6 * i);
                growPoint(f, 6, centroids, 3 * i);
            }
        }

        /**
         * Partitions order[start, end) at the best binned SAH plane, sets the node's axis and leaves the
         * children's boxes in firstFloats and secondFloats; returns the partition point, or −1 if the
         * node should stay a leaf.
         */
        private int split(final int start, final int end, final int node, final int tf) {
            final int count = end - start;
            if (count <= 1)
                return -1;
            final float[] c = taskFloats;
            final float e0 = c[tf + 9] - c[tf + 6], e1 = c[tf + 10] - c[tf + 7], e2 = c[tf + 11] - c[tf + 8];
            final int axis = e0 >= e1 && e0 >= e2 ? 0 : e1 >= e2 ? 1 : 2;
            final float lo = c[tf + 6 + axis];
            final float extent = axis == 0 ? e0 : axis == 1 ? e1 : e2;
            info[node] = axis;
            if (!(extent > 0) || !Float.isFinite(extent))
                return count <= MAX_LEAF ? -1 : halve(start, end);
            final float scale = BINS / extent;
            Arrays.fill(binCounts, 0);
            for (int b = 0; b < BINS; b++) {
                empty(binBounds, 6 * b);
                empty(binCentroids, 6 * b);
            }
            for (int i = start; i < end; i++) {
                final int b = bin(centroids[3 * i + axis], lo, scale);
                binCounts[b]++;
                grow(binBounds, 6 * b, boxes, 6 * i);
                growPoint(binCentroids, 6 * b, centroids, 3 * i);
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
                return count <= MAX_LEAF ? -1 : halve(start, end);
            int i = start, j = end - 1;
            while (i <= j) {
                if (bin(centroids[3 * i + axis], lo, scale) < bestPlane)
                    i++;
                else
                    swap(i, j--);
            }
            if (i == start || i == end)
                return halve(start, end);
            empty(firstFloats, 0);
            empty(firstFloats, 6);
            empty(secondFloats, 0);
            empty(secondFloats, 6);
            for (int b = 0; b < BINS; b++) {
                final float[] side = b < bestPlane ? firstFloats : secondFloats;
                grow(side, 0, binBounds, 6 * b);
                grow(side, 6, binCentroids, 6 * b);
            }
            return i;
        }

        private void swap(final int i, final int j) {
            final int o = order[i];
            order[i] = order[j];
            order[j] = o;
            for (int a = 0; a < 6; a++) {
                final float b = boxes[6 * i + a];
                boxes[6 * i + a] = boxes[6 * j + a];
                boxes[6 * j + a] = b;
            }
            for (int a = 0; a < 3; a++) {
                final float c = centroids[3 * i + a];
                centroids[3 * i + a] = centroids[3 * j + a];
                centroids[3 * j + a] = c;
            }
        }

        /** Splits by count, for items the heuristic cannot separate. */
        private int halve(final int start, final int end) {
            final int mid = start + (end - start) / 2;
            measure(start, mid, firstFloats);
            measure(mid, end, secondFloats);
            return mid;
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

        // Plain comparisons, not Math.min and max: the boxes are finite, so their NaN and signed-zero
        // rules are not needed, and these loops are most of the build time.
        private static void grow(final float[] b, final int at, final float[] src, final int from) {
            for (int a = 0; a < 3; a++) {
                final float lo = src[from + a], hi = src[from + 3 + a];
                if (lo < b[at + a])
                    b[at + a] = lo;
                if (hi > b[at + 3 + a])
                    b[at + 3 + a] = hi;
            }
        }

        private static void growPoint(final float[] b, final int at, final float[] p, final int from) {
            for (int a = 0; a < 3; a++) {
                final float c = p[from + a];
                if (c < b[at + a])
                    b[at + a] = c;
                if (c > b[at + 3 + a])
                    b[at + 3 + a] = c;
            }
        }

        private static float area(final float[] b, final int at) {
            final float x = b[at + 3] - b[at], y = b[at + 4] - b[at + 1], z = b[at + 5] - b[at + 2];
            return x > 0 || y > 0 || z > 0 ? Math.max(0, x) * Math.max(0, y) + Math.max(0, y) * Math.max(0, z)
                    + Math.max(0, z) * Math.max(0, x) : 0;
        }
    }
}
