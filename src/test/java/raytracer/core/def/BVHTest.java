package raytracer.core.def;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Pair;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

@Tag("project")
class BVHTest {

    private static final SingleColor WHITE = new SingleColor(Color.WHITE);

    private static Obj sphere(final float x, final float y, final float z, final float r) {
        return new StandardObj(GeomFactory.createSphere(new Point(x, y, z), r), WHITE);
    }

    private static Obj triangle(final SplittableRandom random, final float spread, final float size) {
        final Point a = new Point((float) random.nextDouble(-spread, spread), (float) random.nextDouble(-spread, spread),
                (float) random.nextDouble(-spread, spread));
        return new StandardObj(GeomFactory.createTriangle(a,
                a.add(new Vec3((float) random.nextDouble(-size, size), (float) random.nextDouble(-size, size),
                        (float) random.nextDouble(-size, size))),
                a.add(new Vec3((float) random.nextDouble(-size, size), (float) random.nextDouble(-size, size),
                        (float) random.nextDouble(-size, size)))),
                WHITE);
    }

    @Test
    void add_one_boxIsTheObjectsBox() {
        final BVH bvh = new BVH();
        final Obj s = sphere(1, 2, 3, 4);

        bvh.add(s);

        assertEquals(s.bbox(), bvh.bbox());
    }

    @Test
    void add_several_boxSurroundsAll() {
        final BVH bvh = new BVH();
        bvh.add(sphere(0, 0, 0, 1));
        bvh.add(sphere(5, 0, 0, 1));

        assertEquals(BBox.create(new Point(-1, -1, -1), new Point(6, 1, 1)), bvh.bbox());
    }

    @Test
    void buildBVH_oneObject_keepsIt() {
        final BVH bvh = new BVH();
        final Obj s = sphere(1, 2, 3, 4);
        bvh.add(s);

        bvh.buildBVH();

        assertEquals(List.of(s), bvh.getObjects());
    }

    @Test
    void calculateMinMax_isRangeOfBoxMinimumPoints() {
        final BVH bvh = new BVH();
        bvh.add(sphere(0, 0, 0, 1));
        bvh.add(sphere(10, -5, 3, 2));

        final Pair<Point, Point> mm = bvh.calculateMinMax();

        assertEquals(new Point(-1, -7, -1), mm.a);
        assertEquals(new Point(8, -1, 1), mm.b);
    }

    @Test
    void calculateMinMax_oneObject_isItsMinimumTwice() {
        final BVH bvh = new BVH();
        final Obj s = sphere(1, 2, 3, 4);
        bvh.add(s);

        final Pair<Point, Point> mm = bvh.calculateMinMax();

        assertEquals(s.bbox().getMin(), mm.a);
        assertEquals(s.bbox().getMin(), mm.b);
    }

    @Test
    void calculateSplitDimension_largestComponent() {
        final BVH bvh = new BVH();

        assertEquals(0, bvh.calculateSplitDimension(new Vec3(1, 0, 0)));
        assertEquals(1, bvh.calculateSplitDimension(new Vec3(1, 3, 2)));
        assertEquals(2, bvh.calculateSplitDimension(new Vec3(1, 3, 4)));
    }

    @Test
    void calculateSplitDimension_ties_takeTheFirst() {
        final BVH bvh = new BVH();

        assertEquals(0, bvh.calculateSplitDimension(new Vec3(2, 2, 2)));
        assertEquals(1, bvh.calculateSplitDimension(new Vec3(1, 2, 2)));
    }

    @Test
    void distributeObjects_minimumBelowSplit_goesToA_elseB() {
        final BVH bvh = new BVH(), a = new BVH(), b = new BVH();
        final Obj below = sphere(0, 0, 0, 1), at = sphere(3, 0, 0, 1), above = sphere(5, 0, 0, 1);
        bvh.add(below);
        bvh.add(at);
        bvh.add(above);

        bvh.distributeObjects(a, b, 0, 2);

        assertEquals(List.of(below), a.getObjects());
        assertEquals(List.of(at, above), b.getObjects());
    }

    @Test
    void buildBVH_atThreshold_staysALeaf() {
        final BVH bvh = new BVH();
        for (int i = 0; i < BVHBase.THRESHOLD; i++)
            bvh.add(sphere(10 * i, 0, 0, 1));

        bvh.buildBVH();

        assertEquals(BVHBase.THRESHOLD, bvh.getObjects().size());
    }

    @Test
    void buildBVH_overThreshold_objectsAreExactlyTwoChildren() {
        final BVH bvh = new BVH();
        for (int i = 0; i <= BVHBase.THRESHOLD; i++)
            bvh.add(sphere(10 * i, 0, 0, 1));

        bvh.buildBVH();

        assertEquals(2, bvh.getObjects().size());
        final BVH a = assertInstanceOf(BVH.class, bvh.getObjects().get(0));
        final BVH b = assertInstanceOf(BVH.class, bvh.getObjects().get(1));
        // Minimum points range over x −1 … 39, so the split is at x = 19.
        assertEquals(2, a.getObjects().size());
        assertEquals(3, b.getObjects().size());
    }

    @Test
    void buildBVH_identicalBoxes_terminatesAsOneLeaf() {
        final BVH bvh = new BVH();
        for (int i = 0; i < 1000; i++)
            bvh.add(sphere(1, 1, 1, 1));

        bvh.buildBVH();

        assertEquals(1000, bvh.getObjects().size());
    }

    @Test
    void buildBVH_geometricSpacing_doesNotOverflowTheStack() {
        // Each split peels off only the farthest objects: a tree as deep as floats allow.
        final BVH bvh = new BVH();
        for (int i = 0; i < 20_000; i++)
            bvh.add(sphere((float) Math.pow(2, -i % 140), (float) Math.pow(2, -(i / 140) % 140), 0, 1e-30f));

        bvh.buildBVH();

        assertTrue(depth(bvh) > 100, "depth " + depth(bvh));
        assertTrue(bvh.hit(new Ray(new Point(0.5f, 1, -1), Vec3.Z), null, 0, Float.POSITIVE_INFINITY).hits());
        assertFalse(bvh.hit(new Ray(new Point(0.75f, 0.75f, -1), Vec3.Z), null, 0, Float.POSITIVE_INFINITY).hits());
    }

    private static int depth(final BVH root) {
        int deepest = 0;
        final List<Pair<BVH, Integer>> pending = new ArrayList<>(List.of(new Pair<>(root, 1)));
        while (!pending.isEmpty()) {
            final Pair<BVH, Integer> node = pending.remove(pending.size() - 1);
            deepest = Math.max(deepest, node.b);
            for (final Obj o : node.a.getObjects())
                if (o instanceof BVH)
                    pending.add(new Pair<>((BVH) o, node.b + 1));
        }
        return deepest;
    }

    @Test
    void buildBVH_manyObjects_everyObjectStaysReachable() {
        final SplittableRandom random = new SplittableRandom(3);
        final BVH bvh = new BVH();
        final int n = 200_000;
        for (int i = 0; i < n; i++)
            bvh.add(triangle(random, 100, 1));

        bvh.buildBVH();

        assertEquals(n, countLeaves(bvh));
    }

    private static int countLeaves(final BVH root) {
        int leaves = 0;
        final List<Obj> pending = new ArrayList<>(root.getObjects());
        while (!pending.isEmpty()) {
            final Obj o = pending.remove(pending.size() - 1);
            if (o instanceof BVH)
                pending.addAll(((BVH) o).getObjects());
            else
                leaves++;
        }
        return leaves;
    }

    @Test
    void hit_randomRays_sameNearestHitAsSimpleAccelerator() {
        final SplittableRandom random = new SplittableRandom(42);
        final BVH bvh = new BVH();
        final SimpleAccelerator list = new SimpleAccelerator();
        for (int i = 0; i < 2000; i++) {
            final Obj o = i % 5 == 0
                    ? sphere((float) random.nextDouble(-20, 20), (float) random.nextDouble(-20, 20),
                            (float) random.nextDouble(-20, 20), (float) random.nextDouble(0.1, 2))
                    : triangle(random, 20, 3);
            bvh.add(o);
            list.add(o);
        }
        bvh.buildBVH();

        int hits = 0;
        for (int i = 0; i < 5000; i++) {
            final Point o = new Point((float) random.nextDouble(-40, 40), (float) random.nextDouble(-40, 40),
                    (float) random.nextDouble(-40, 40));
            final Vec3 towards = new Point((float) random.nextDouble(-20, 20), (float) random.nextDouble(-20, 20),
                    (float) random.nextDouble(-20, 20)).sub(o).normalized();
            final Ray ray = new Ray(o, towards);

            final Hit expected = list.hit(ray, null, 0, Float.POSITIVE_INFINITY);
            final Hit actual = bvh.hit(ray, null, 0, Float.POSITIVE_INFINITY);

            assertEquals(expected.hits(), actual.hits(), "ray " + i);
            if (expected.hits()) {
                hits++;
                assertEquals(expected.getParameter(), actual.getParameter(), "ray " + i);
                assertSame(expected.get(), actual.get(), "ray " + i);
            }
        }
        assertTrue(hits > 1000, "only " + hits + " rays hit something");
    }

    @Test
    void hit_empty_misses() {
        assertFalse(new BVH().hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, Float.POSITIVE_INFINITY).hits());
    }
}
