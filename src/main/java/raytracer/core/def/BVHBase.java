package raytracer.core.def;

import java.util.List;

import raytracer.core.Obj;
import raytracer.math.Pair;
import raytracer.math.Point;
import raytracer.math.Vec3;

/**
 * The course's bounding volume hierarchy: a node holds objects until {@link #buildBVH()} splits it
 * into two child nodes, which then are its only objects.
 */
public abstract class BVHBase extends Accelerator {

    /** A node with more objects than this is split. */
    public static final int THRESHOLD = 4;

    public BVHBase() {
    }

    /** The node's objects: what was added, or after a split its two children. */
    public abstract List<Obj> getObjects();

    /** Splits this node, and its children, until no node holds more than THRESHOLD objects. */
    public abstract void buildBVH();

    /** The component-wise minimum and maximum of the objects' box minimum points. */
    public abstract Pair<Point, Point> calculateMinMax();

    /** The axis (0 = x, 1 = y, 2 = z) along which a box of the given size is split. */
    public abstract int calculateSplitDimension(Vec3 size);

    /** Adds each object to a if its box minimum along splitdim is below splitpos, else to b. */
    public abstract void distributeObjects(BVHBase a, BVHBase b, int splitdim, float splitpos);
}
