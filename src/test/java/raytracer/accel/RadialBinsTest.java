package raytracer.accel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.kernel.ShapeBounds;

/**
 * How the bins are laid out: where a shape is listed, and when there are none. That searches
 * through them find what the tree finds is {@code raytracer.engine.BinnedSearchTest}'s.
 */
@Tag("project")
class RadialBinsTest {

    /** Items numbered 0, 1, …, with their boxes and (for triangles) corners, as a search gives them. */
    private static final class Items {
        private int n;
        private float[] boxes = new float[0], corners = new float[0];

        Items triangle(final float... v) {
            grow();
            ShapeBounds.triangle(v, 0, boxes, 6 * n);
            System.arraycopy(v, 0, corners, 9 * n++, 9);
            return this;
        }

        Items sphere(final float cx, final float cy, final float cz, final float r) {
            grow();
            ShapeBounds.sphere(cx, cy, cz, r, boxes, 6 * n);
            corners[9 * n++] = Float.NaN;
            return this;
        }

        private void grow() {
            if (6 * (n + 1) > boxes.length) {
                boxes = Arrays.copyOf(boxes, 12 * (n + 1));
                corners = Arrays.copyOf(corners, 18 * (n + 1));
            }
        }

        RadialBins around(final float cx, final float cy, final float cz) {
            final int[] items = new int[n];
            for (int i = 0; i < n; i++)
                items[i] = i;
            return RadialBins.build(cx, cy, cz, items, Arrays.copyOf(boxes, 6 * n), Arrays.copyOf(corners, 9 * n));
        }
    }

    @Test
    void build_thinDiagonalTriangle_isListedOnlyWhereItsImageIs() {
        final Items items = new Items();
        // The sliver's box is the whole grid; 63 small triangles in a corner of it give the grid its cells.
        items.triangle(-10, -10, 10, 10, 10, 10, -10.1f, -9.9f, 10);
        for (int i = 0; i < 63; i++) {
            final float x = 8 + i % 8 * 0.25f, y = -10 + i / 8 * 0.25f;
            items.triangle(x, y, 10, x + 0.1f, y, 10, x, y + 0.1f, 10);
        }
        final RadialBins bins = items.around(0, 0, 0);
        assertNotNull(bins);

        // Listed in every cell of its box, the sliver alone would make as many entries as there are cells.
        assertTrue(bins.entryCount() < bins.cells() / 2, bins.entryCount() + " entries in " + bins.cells() + " cells");
        assertTrue(bins.entryCount() >= bins.columns(), bins.entryCount() + " entries: the diagonal crosses every column");
    }

    @Test
    void build_rowsBeyondTheEntryBudget_givesNoneBeforeListingThem() {
        // Full-height slivers: each spans every row of the grid.
        final Items items = new Items();
        for (int i = 0; i < 60_000; i++) {
            final float x = -10 + 20f * i / 60_000;
            items.triangle(x, -10, 10, x + 1e-4f, -10, 10, x, 10, 10);
        }
        final com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) java.lang.management.ManagementFactory
                .getThreadMXBean();
        final long before = threads.getThreadAllocatedBytes(Thread.currentThread().getId());

        assertNull(items.around(0, 0, 0));
        final long allocated = threads.getThreadAllocatedBytes(Thread.currentThread().getId()) - before;
        assertTrue(allocated < 64L << 20, allocated + " bytes allocated to find that out");
    }

    @Test
    void build_manyShapesAroundTheCentre_givesNone() {
        final Items items = new Items();
        for (int i = 0; i < 200; i++)
            items.sphere((float) Math.cos(i), (float) Math.sin(i), i % 7 - 3, 0.1f);

        assertNull(items.around(0, 0, 0));
    }

    @Test
    void build_sphereAroundTheCentre_isTestedEverywhere() {
        final RadialBins bins = new Items().sphere(0, 0, 0, 2).sphere(0, 0, 10, 1).around(0, 0, 0);
        assertNotNull(bins);

        assertEquals(1, bins.everywhere().length);
        assertEquals(0, bins.everywhere()[0]);
    }
}
