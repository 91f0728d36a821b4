package raytracer.core.def;

import java.util.List;

import raytracer.core.Obj;
import raytracer.math.Pair;
import raytracer.math.Point;
import raytracer.math.Vec3;
import raytracer.provenance.Own;

/**
 * The course's bounding volume hierarchy: a node holds objects until {@link #buildBVH()} splits it
 * into two child nodes, which then are its only objects.
 *
 * <p>The course has two editions of this class, and solutions of both compile against this one.
 * 2015–2021 asks for {@link #calculateMinMax()} and passes the size of that range to
 * {@link #calculateSplitDimension}; 2023–2024 asks for {@link #calculateMaxOfMinPoints()} and passes
 * the extent from the node box's minimum to that point. A solution overrides the method of its
 * edition; the other one keeps the definition here, computed from {@link #getObjects()}.
 */
public abstract class BVHBase extends Accelerator implements Own {

    /** A node with more objects than this is split. */
    public static final int THRESHOLD = 4;

    public BVHBase() {
    }

    /** The node's objects: what was added, or after a split its two children. */
    public abstract List<Obj> getObjects();

    /** Splits this node, and its children, until no node holds more than THRESHOLD objects. */
    public abstract void buildBVH();

    /**
     * The 2015–2021 edition: the component-wise minimum and maximum of the objects' box minimum points
     * ((+∞, +∞, +∞) and (−∞, −∞, −∞) for a node without objects).
     */
    public Pair<Point, Point> calculateMinMax() {
        Point min = new Point(Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY);
        Point max = new Point(Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY);
        for (final Obj o : getObjects()) {
            final Point p = o.bbox().getMin();
            min = min.min(p);
            max = max.max(p);
        }
        return new Pair<>(min, max);
    }

    /**
     * The 2023–2024 edition: the component-wise maximum of the objects' box minimum points
     * ((−∞, −∞, −∞) for a node without objects).
     */
    public Point calculateMaxOfMinPoints() {
        return calculateMinMax().b;
    }

    /**
     * The axis (0 = x, 1 = y, 2 = z) along which to split: the largest component of size (2015–2021:
     * the size of {@link #calculateMinMax()}'s range; 2023–2024: the extent from the box's minimum to
     * {@link #calculateMaxOfMinPoints()}).
     */
    public abstract int calculateSplitDimension(Vec3 size);

    /** Adds each object to a if its box minimum along splitdim is below splitpos, else to b. */
    public abstract void distributeObjects(BVHBase a, BVHBase b, int splitdim, float splitpos);
}
