package raytracer.accel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class FlatBvhTest {

    private static float[] randomBoxes(final int n, final long seed) {
        final SplittableRandom random = new SplittableRandom(seed);
        final float[] boxes = new float[6 * n];
        for (int k = 0; k < n; k++)
            for (int a = 0; a < 3; a++) {
                final float c = (float) random.nextDouble(-100, 100), h = (float) random.nextDouble(0, 2);
                boxes[6 * k + a] = c - h;
                boxes[6 * k + 3 + a] = c + h;
            }
        return boxes;
    }

    @Test
    void build_everyItemInExactlyOneLeaf_withinItsLeafsBox() {
        assertLeavesPartitionTheItems(10_000);
    }

    @Test
    void build_largeInput_builtOnTwoThreads_isAsConsistent() {
        assertLeavesPartitionTheItems(150_000);
    }

    @Test
    void build_veryLargeInput_builtFromMortonCodes_isAsConsistent() {
        assertLeavesPartitionTheItems(FlatBvh.MORTON_ITEMS + 1);
    }

    private static void assertLeavesPartitionTheItems(final int n) {
        final float[] boxes = randomBoxes(n, 1);

        final FlatBvh bvh = FlatBvh.build(boxes, n);

        final int[] seen = new int[n];
        for (int node = 0; node < bvh.nodeCount; node++) {
            if (!bvh.isLeaf(node))
                continue;
            assertTrue(bvh.count(node) <= FlatBvh.MAX_LEAF, "leaf of " + bvh.count(node));
            for (int i = bvh.first(node); i < bvh.first(node) + bvh.count(node); i++) {
                final int k = bvh.order[i];
                seen[k]++;
                for (int a = 0; a < 3; a++) {
                    assertTrue(bvh.bound(node, a) <= boxes[6 * k + a]);
                    assertTrue(bvh.bound(node, 3 + a) >= boxes[6 * k + 3 + a]);
                }
            }
        }
        assertTrue(Arrays.stream(seen).allMatch(c -> c == 1));
        assertChildrenEnclosed(bvh);
    }

    @Test
    void build_innerNodes_encloseTheirChildren() {
        assertChildrenEnclosed(FlatBvh.build(randomBoxes(5000, 2), 5000));
    }

    private static void assertChildrenEnclosed(final FlatBvh bvh) {
        for (int node = 0; node < bvh.nodeCount; node++) {
            if (bvh.isLeaf(node))
                continue;
            for (final int c : new int[] { node + 1, bvh.secondChild(node) })
                for (int a = 0; a < 3; a++) {
                    assertTrue(bvh.bound(node, a) <= bvh.bound(c, a));
                    assertTrue(bvh.bound(node, 3 + a) >= bvh.bound(c, 3 + a));
                }
        }
    }

    @Test
    void build_identicalBoxes_terminatesWithSmallLeaves() {
        assertIdenticalBoxesBalanced(1000, 12);
    }

    @Test
    void build_veryManyIdenticalBoxes_terminatesWithSmallLeaves() {
        assertIdenticalBoxesBalanced(FlatBvh.MORTON_ITEMS, 18);
    }

    private static void assertIdenticalBoxesBalanced(final int n, final int maxDepth) {
        final float[] boxes = new float[6 * n];
        for (int k = 0; k < n; k++)
            System.arraycopy(new float[] { 0, 0, 0, 1, 1, 1 }, 0, boxes, 6 * k, 6);

        final FlatBvh bvh = FlatBvh.build(boxes, n);

        assertTrue(bvh.depth <= maxDepth, "depth " + bvh.depth);
        assertEquals(n, Arrays.stream(bvh.order).distinct().count());
    }
}
