package raytracer.core.def;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.math.Pair;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.provenance.Own;

/**
 * The course's bounding volume hierarchy, of both editions ({@link BVHBase}). A node splits at the
 * midpoint of the range of its objects' box minimum points, along the axis where that range is
 * largest, while it holds more than {@link #THRESHOLD} objects and the split separates something. Its
 * search is the course SimpleAccelerator's, node by node ({@link NearestHit}): of equal distances
 * the hit of the object it tries first wins.
 */
public class BVH extends BVHBase implements Own {

    private final List<Obj> objects = new ArrayList<>();
    private BBox bbox = BBox.EMPTY;

    public BVH() {
    }

    @Override
    public BBox bbox() {
        return bbox;
    }

    @Override
    public void add(final Obj obj) {
        if (obj == null)
            throw new IllegalArgumentException("cannot add a null object to a BVH: it has no box to grow by");
        objects.add(obj);
        bbox = BBox.surround(bbox, obj.bbox());
    }

    /** The node's objects, live: after {@link #buildBVH()} an inner node's are its two children. */
    @Override
    public List<Obj> getObjects() {
        return objects;
    }

    /**
     * Splits this node and then its children. The work list replaces recursion, so a deep tree
     * (points spread over many orders of magnitude) cannot overflow the stack.
     */
    @Override
    public void buildBVH() {
        final Deque<BVH> pending = new ArrayDeque<>();
        pending.push(this);
        while (!pending.isEmpty()) {
            final BVH node = pending.pop();
            if (node.split()) {
                pending.push((BVH) node.objects.get(1));
                pending.push((BVH) node.objects.get(0));
            }
        }
    }

    /** Splits this node into two children if it is over the threshold and the split separates. */
    private boolean split() {
        if (objects.size() <= THRESHOLD)
            return false;
        final Pair<Point, Point> range = calculateMinMax();
        final int dim = calculateSplitDimension(range.b.sub(range.a));
        // Halves added, not the sum halved: min + max may overflow where each is finite.
        final float pos = range.a.get(dim) / 2 + range.b.get(dim) / 2;
        final BVH a = new BVH(), b = new BVH();
        distributeObjects(a, b, dim, pos);
        if (a.objects.isEmpty() || b.objects.isEmpty())
            return false;
        objects.clear();
        objects.add(a);
        objects.add(b);
        return true;
    }

    @Override
    public Pair<Point, Point> calculateMinMax() {
        float minX = Float.POSITIVE_INFINITY, minY = Float.POSITIVE_INFINITY, minZ = Float.POSITIVE_INFINITY;
        float maxX = Float.NEGATIVE_INFINITY, maxY = Float.NEGATIVE_INFINITY, maxZ = Float.NEGATIVE_INFINITY;
        for (final Obj o : objects) {
            final Point p = o.bbox().getMin();
            minX = Math.min(minX, p.x());
            minY = Math.min(minY, p.y());
            minZ = Math.min(minZ, p.z());
            maxX = Math.max(maxX, p.x());
            maxY = Math.max(maxY, p.y());
            maxZ = Math.max(maxZ, p.z());
        }
        return new Pair<>(new Point(minX, minY, minZ), new Point(maxX, maxY, maxZ));
    }

    /**
     * The same as BVHBase's default, declared here because a solution of the 2023–24 edition declares
     * it: check tells a BVH's edition by the methods it declares, and this one is of both.
     */
    @Override
    public Point calculateMaxOfMinPoints() {
        return calculateMinMax().b;
    }

    /** The index of the largest component; the first of equal ones. */
    @Override
    public int calculateSplitDimension(final Vec3 size) {
        if (size.x() >= size.y() && size.x() >= size.z())
            return 0;
        return size.y() >= size.z() ? 1 : 2;
    }

    @Override
    public void distributeObjects(final BVHBase a, final BVHBase b, final int splitdim, final float splitpos) {
        for (final Obj o : objects)
            (o.bbox().getMin().get(splitdim) < splitpos ? a : b).add(o);
    }

    @Override
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        if (!bbox.hit(ray, tmin, tmax).hits())
            return Hit.No.get();
        return NearestHit.among(objects, ray, tmin, tmax);
    }

    @Override
    public String toString() {
        return "BVH[" + objects.size() + " objects, " + bbox + "]";
    }
}
