package raytracer.accel;

import java.util.Arrays;

/**
 * Builds a {@link FlatBvh} for many items in time linear in their number: the items are sorted by
 * the Morton code of their box centres (10 bits per axis, interleaved: nearby centres get nearby
 * codes), each node splits its range of codes where their highest differing bit changes, and the
 * boxes are gathered bottom-up afterwards. The trees are somewhat worse to search than the surface
 * area heuristic's, and many times faster to build.
 */
final class MortonBuilder {

    /** Items per leaf, at most. */
    private static final int LEAF = 4;
    private static final int BITS = 10, CELLS = 1 << BITS;
    private static final int NODE = FlatBvh.NODE;

    private final int[] codes, order;
    private float[] nodes;
    private int nodeCount, depth;

    private MortonBuilder(final int[] codes, final int[] order) {
        this.codes = codes;
        this.order = order;
        this.nodes = new float[NODE * Math.max(1, 2 * (order.length / LEAF) + 1)];
    }

    static FlatBvh build(final float[] boxes, final int n) {
        final int[] keys = new int[n];
        mortonCodes(boxes, n, keys);
        final int[] order = new int[n];
        final int[] sorted = sort(keys, order);
        final MortonBuilder b = new MortonBuilder(sorted, order);
        b.topology();
        b.gatherBoxes(boxes);
        return new FlatBvh(order, Arrays.copyOf(b.nodes, NODE * b.nodeCount), b.depth);
    }

    /** The Morton codes of the items' box centres within the box of all centres. */
    private static void mortonCodes(final float[] boxes, final int n, final int[] codes) {
        final float[] lo = { Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY };
        final float[] hi = { Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY };
        for (int k = 0; k < n; k++)
            for (int a = 0; a < 3; a++) {
                final float c = boxes[6 * k + a] * 0.5f + boxes[6 * k + 3 + a] * 0.5f;
                if (c < lo[a])
                    lo[a] = c;
                if (c > hi[a])
                    hi[a] = c;
            }
        final float[] scale = new float[3];
        for (int a = 0; a < 3; a++)
            scale[a] = hi[a] > lo[a] ? (CELLS - 1) / (hi[a] - lo[a]) : 0;
        for (int k = 0; k < n; k++) {
            int code = 0;
            for (int a = 0; a < 3; a++) {
                final float c = boxes[6 * k + a] * 0.5f + boxes[6 * k + 3 + a] * 0.5f;
                final int cell = Math.min(CELLS - 1, Math.max(0, (int) ((c - lo[a]) * scale[a])));
                code |= spread(cell) << (2 - a);
            }
            codes[k] = code;
        }
    }

    /** The 10 bits of v moved to every third position (bit i to bit 3i). */
    private static int spread(int v) {
        v = (v | v << 16) & 0x030000FF;
        v = (v | v << 8) & 0x0300F00F;
        v = (v | v << 4) & 0x030C30C3;
        v = (v | v << 2) & 0x09249249;
        return v;
    }

    /** Sorts the items by code (a stable radix sort): order receives their indices, the result their codes. */
    private static int[] sort(final int[] keys, final int[] order) {
        final int n = keys.length;
        int[] k = keys, idx = new int[n], k2 = new int[n], idx2 = order;
        for (int i = 0; i < n; i++)
            idx[i] = i;
        final int[] count = new int[1 << 10];
        for (int shift = 0; shift < 3 * BITS; shift += 10) {
            Arrays.fill(count, 0);
            for (int i = 0; i < n; i++)
                count[(k[i] >>> shift) & 1023]++;
            for (int b = 0, sum = 0; b < count.length; b++) {
                final int c = count[b];
                count[b] = sum;
                sum += c;
            }
            for (int i = 0; i < n; i++) {
                final int at = count[(k[i] >>> shift) & 1023]++;
                k2[at] = k[i];
                idx2[at] = idx[i];
            }
            final int[] tk = k, ti = idx;
            k = k2;
            idx = idx2;
            k2 = tk;
            idx2 = ti;
        }
        // Three passes: the sorted indices are in the array that was order's partner; copy them over.
        if (idx != order)
            System.arraycopy(idx, 0, order, 0, n);
        return k;
    }

    private int newNode() {
        if (NODE * (nodeCount + 1) > nodes.length)
            nodes = Arrays.copyOf(nodes, 2 * nodes.length);
        return nodeCount++;
    }

    private void set(final int node, final int word, final int value) {
        nodes[NODE * node + 6 + word] = Float.intBitsToFloat(value);
    }

    /** The nodes, depth first, each range split where its codes' highest differing bit changes. */
    private void topology() {
        // Per task: start, end, depth, the parent waiting for its second child (−1: none).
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
                set(parent, 0, node);
            depth = Math.max(depth, level);
            if (end - start <= LEAF) {
                set(node, 0, -1 - start);
                set(node, 1, end - start);
                continue;
            }
            final int mid = split(start, end);
            set(node, 1, 0);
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
    }

    /** Where [start, end) splits: after the last code that agrees with the first beyond their common prefix. */
    private int split(final int start, final int end) {
        final int first = codes[start], last = codes[end - 1];
        if (first == last)
            return start + (end - start) / 2;
        final int prefix = Integer.numberOfLeadingZeros(first ^ last);
        // Binary search for the last position whose code shares more than prefix leading bits with first.
        int lo = start, hi = end - 1;
        while (hi - lo > 1) {
            final int m = (lo + hi) >>> 1;
            if (Integer.numberOfLeadingZeros(first ^ codes[m]) > prefix)
                lo = m;
            else
                hi = m;
        }
        return lo + 1;
    }

    /** Each node's box: its items' boxes for a leaf, its children's for an inner node (children come later). */
    private void gatherBoxes(final float[] boxes) {
        for (int node = nodeCount - 1; node >= 0; node--) {
            final int at = NODE * node;
            for (int a = 0; a < 3; a++) {
                nodes[at + a] = Float.POSITIVE_INFINITY;
                nodes[at + 3 + a] = Float.NEGATIVE_INFINITY;
            }
            final int c = Float.floatToRawIntBits(nodes[at + 6]);
            if (c < 0) {
                for (int i = -1 - c, end = i + Float.floatToRawIntBits(nodes[at + 7]); i < end; i++)
                    grow(nodes, at, boxes, 6 * order[i]);
            } else {
                grow(nodes, at, nodes, NODE * (node + 1));
                grow(nodes, at, nodes, NODE * c);
            }
        }
    }

    private static void grow(final float[] b, final int at, final float[] src, final int from) {
        for (int a = 0; a < 3; a++) {
            if (src[from + a] < b[at + a])
                b[at + a] = src[from + a];
            if (src[from + 3 + a] > b[at + 3 + a])
                b[at + 3 + a] = src[from + 3 + a];
        }
    }
}
