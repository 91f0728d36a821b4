package raytracer.check.course;

import static raytracer.check.course.BehaviourChecks.INF;
import static raytracer.check.course.BehaviourChecks.gray;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.SplittableRandom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.Shader;
import raytracer.core.def.Accelerator;
import raytracer.core.def.BVH;
import raytracer.core.def.BVHBase;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.BBox;
import raytracer.geom.GeomFactory;
import raytracer.math.Pair;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * The course's BVH, held to the contract of the edition it implements: its parts, its build, its
 * structure, termination, and an empty one.
 */
final class BvhChecks {

    private BvhChecks() {
    }

    /**
     * A new BVH of the submission's, as an accelerator: the one place outside this class's checks that
     * names the class, so that a check of another class does not need it to link (a missing BVH fails
     * the checks that use one, not the catalog).
     */
    static Accelerator emptyBvh() {
        return new BVH();
    }

    /** A sphere of radius 0.5 whose box minimum is the given point. */
    private static Obj sphereAtMin(final float x, final float y, final float z) {
        return new StandardObj(GeomFactory.createSphere(new Point(x + 0.5f, y + 0.5f, z + 0.5f), 0.5f), gray());
    }

    static Verdict bvhParts() {
        final Tally tally = new Tally();
        final BVH bvh = new BVH();
        final Obj o1 = sphereAtMin(1, -2, 3), o2 = sphereAtMin(-4, 5, 0), o3 = sphereAtMin(2, 0, -6);
        bvh.add(o1);
        bvh.add(o2);
        bvh.add(o3);
        final Edition edition = Edition.ofBvh();
        if (edition != Edition.EDITION_2023) {
            final Pair<Point, Point> range = bvh.calculateMinMax();
            tally.that(range.a.equals(new Point(-4, -2, -6)) && range.b.equals(new Point(2, 5, 3)),
                    "calculateMinMax gives " + range.a + " … " + range.b
                            + ", expected the range of the boxes' minimum points (-4, -2, -6) … (2, 5, 3)");
        }
        if (edition != Edition.EDITION_2015) {
            final Point maxOfMins = bvh.calculateMaxOfMinPoints();
            tally.that(maxOfMins.equals(new Point(2, 5, 3)), "calculateMaxOfMinPoints gives " + maxOfMins
                    + ", expected the component-wise maximum of the boxes' minimum points (2, 5, 3)");
        }
        tally.that(bvh.bbox().equals(BBox.create(new Point(-4, -2, -6), new Point(3, 6, 4))),
                "the box after add is " + bvh.bbox() + ", expected the objects' boxes surrounded");
        tally.that(bvh.calculateSplitDimension(new Vec3(3, 1, 2)) == 0, "calculateSplitDimension(3, 1, 2) is not 0");
        tally.that(bvh.calculateSplitDimension(new Vec3(1, 3, 2)) == 1, "calculateSplitDimension(1, 3, 2) is not 1");
        tally.that(bvh.calculateSplitDimension(new Vec3(1, 2, 3)) == 2, "calculateSplitDimension(1, 2, 3) is not 2");
        final BVH a = new BVH(), b = new BVH();
        bvh.distributeObjects(a, b, 0, 1);
        tally.that(a.getObjects().size() == 1 && a.getObjects().get(0) == o2,
                "distributeObjects along x at 1: 'a' must hold exactly the object whose box minimum is below 1");
        tally.that(b.getObjects().size() == 2 && b.getObjects().contains(o1) && b.getObjects().contains(o3),
                "distributeObjects along x at 1: 'b' must hold the two others (a minimum of 1 is not below 1)");
        return tally.verdict();
    }

    private static List<Obj> randomSpheres(final int count, final long seed) {
        final SplittableRandom random = new SplittableRandom(seed);
        final List<Obj> objects = new ArrayList<>();
        for (int i = 0; i < count; i++)
            objects.add(new StandardObj(GeomFactory.createSphere(new Point((float) random.nextDouble(-20, 20),
                    (float) random.nextDouble(-20, 20), (float) random.nextDouble(-20, 20)),
                    (float) random.nextDouble(0.1, 1.5)), gray()));
        return objects;
    }

    /** The objects under a node: the leaves' objects, through every BVHBase child. */
    private static void leaves(final BVHBase node, final Map<Obj, Integer> found, final int depth) {
        if (depth > 10_000)
            throw new IllegalStateException("the tree is more than 10,000 levels deep or has a cycle");
        for (final Obj o : node.getObjects())
            if (o instanceof BVHBase)
                leaves((BVHBase) o, found, depth + 1);
            else
                found.merge(o, 1, Integer::sum);
    }

    static Verdict bvhBuild() {
        final Tally tally = new Tally();
        final List<Obj> objects = randomSpheres(400, 13);
        final BVH bvh = new BVH();
        final SimpleAccelerator list = new SimpleAccelerator();
        objects.forEach(bvh::add);
        objects.forEach(list::add);
        bvh.buildBVH();
        final SplittableRandom random = new SplittableRandom(14);
        int differ = 0;
        final int rays = 2000;
        for (int i = 0; i < rays; i++) {
            final Point o = new Point((float) random.nextDouble(-30, 30), (float) random.nextDouble(-30, 30),
                    (float) random.nextDouble(-30, 30));
            final Vec3 d = new Point((float) random.nextDouble(-20, 20), (float) random.nextDouble(-20, 20),
                    (float) random.nextDouble(-20, 20)).sub(o).normalized();
            final Ray ray = new Ray(o, d);
            // As the course's SimpleAccelerator asks an element: the element itself as the object, from 0.
            final Hit x = bvh.hit(ray, bvh, 0, INF), y = list.hit(ray, null, 0, INF);
            if (x == null) {
                tally.that(false, "BVH.hit returned null instead of a Hit (a miss is Hit.No.get())");
                return tally.verdict();
            }
            if (x.hits() != y.hits() || x.hits() && Math.abs(x.getParameter() - y.getParameter()) > 1e-4f)
                differ++;
        }
        tally.that(differ == 0, differ + " of " + rays + " rays find another nearest hit than a SimpleAccelerator");
        final BVH four = new BVH();
        final List<Obj> small = randomSpheres(BVHBase.THRESHOLD, 15);
        small.forEach(four::add);
        four.buildBVH();
        tally.that(four.getObjects().size() == BVHBase.THRESHOLD && four.getObjects().containsAll(small),
                "a node of THRESHOLD objects must stay a leaf holding them");
        return tally.verdict();
    }

    static Verdict bvhStructure() {
        final Tally tally = new Tally();
        final List<Obj> objects = randomSpheres(400, 13);
        final BVH bvh = new BVH();
        objects.forEach(bvh::add);
        bvh.buildBVH();
        final List<Obj> top = bvh.getObjects();
        tally.that(top.size() == 2 && top.stream().allMatch(o -> o instanceof BVHBase),
                "after buildBVH a node of 400 objects holds " + top.size() + " objects, expected its two child BVHs");
        final Map<Obj, Integer> found = new IdentityHashMap<>();
        leaves(bvh, found, 0);
        tally.that(found.size() == objects.size() && found.values().stream().allMatch(n -> n == 1),
                found.size() + " of 400 objects are in the tree's leaves, or some more than once");
        return tally.verdict();
    }

    static Verdict bvhEmpty() {
        final Tally tally = new Tally();
        final BVH empty = new BVH();
        empty.buildBVH();
        final Hit h = empty.hit(new Ray(Point.ORIGIN, Vec3.Z), empty, 0, INF);
        tally.that(h != null && !h.hits(), h == null ? "an empty BVH's hit returned null (a miss is Hit.No.get())"
                : "an empty BVH is hit");
        return tally.verdict();
    }

    static Verdict bvhTermination() {
        final Tally tally = new Tally();
        final BVH one = new BVH();
        final Obj only = sphereAtMin(0, 0, 5);
        one.add(only);
        one.buildBVH();
        tally.that(one.getObjects().size() == 1 && one.getObjects().get(0) == only,
                "a BVH of one object must keep just it");
        final Hit h = one.hit(new Ray(new Point(0.5f, 0.5f, 0), Vec3.Z), one, 0, INF);
        tally.that(h != null && h.hits(), h == null ? "a BVH of one object returned null for a ray at it"
                : "a BVH of one object misses it");
        final BVH same = new BVH();
        for (int i = 0; i < 50; i++)
            same.add(sphereAtMin(1, 2, 3));
        same.buildBVH();
        final Map<Obj, Integer> found = new IdentityHashMap<>();
        leaves(same, found, 0);
        tally.that(found.size() == 50, "of 50 objects with the same box, " + found.size() + " are in the leaves");
        return tally.verdict();
    }

    /**
     * The time of buildBVH over the 200,000 triangles of {@link LargeGrid}, made with GeomFactory and
     * added to the BVH by the check, so that the time is the build's alone, whatever the OBJ reader costs.
     */
    static Verdict buildLarge() {
        final BVH bvh = new BVH();
        final Shader gray = gray();
        LargeGrid.triangles((a, b, c) -> bvh.add(new StandardObj(GeomFactory.createTriangle(a, b, c), gray)));
        final long t0 = System.nanoTime();
        bvh.buildBVH();
        final double s = (System.nanoTime() - t0) / 1e9;
        return Verdict.timed(s, String.format(Locale.ROOT, "%.2f s", s));
    }
}
