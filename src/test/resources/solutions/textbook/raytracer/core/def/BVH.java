package raytracer.core.def;

import java.util.ArrayList;
import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/** The 2023–2024 edition's BVH as its text describes it. */
public class BVH extends BVHBase {

    private final List<Obj> objects = new ArrayList<>();
    private BBox box = BBox.EMPTY;

    @Override
    public BBox bbox() {
        return box;
    }

    @Override
    public void add(final Obj prim) {
        objects.add(prim);
        box = BBox.surround(box, prim.bbox());
    }

    @Override
    public void buildBVH() {
        if (objects.size() <= THRESHOLD)
            return;
        final Point maxOfMins = calculateMaxOfMinPoints();
        final int dim = calculateSplitDimension(maxOfMins.sub(box.getMin()));
        final float pos = (box.getMin().get(dim) + maxOfMins.get(dim)) / 2;
        final BVH a = new BVH(), b = new BVH();
        distributeObjects(a, b, dim, pos);
        if (a.objects.isEmpty() || b.objects.isEmpty())
            return;
        objects.clear();
        objects.add(a);
        objects.add(b);
        a.buildBVH();
        b.buildBVH();
    }

    @Override
    public Point calculateMaxOfMinPoints() {
        Point max = new Point(Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY);
        for (final Obj o : objects)
            max = max.max(o.bbox().getMin());
        return max;
    }

    @Override
    public int calculateSplitDimension(final Vec3 extent) {
        if (extent.x() >= extent.y() && extent.x() >= extent.z())
            return 0;
        return extent.y() >= extent.z() ? 1 : 2;
    }

    @Override
    public void distributeObjects(final BVHBase a, final BVHBase b, final int splitdim, final float splitpos) {
        for (final Obj o : objects)
            (o.bbox().getMin().get(splitdim) < splitpos ? a : b).add(o);
    }

    @Override
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        if (!box.hit(ray, tmin, tmax).hits())
            return Hit.No.get();
        Hit nearest = Hit.No.get();
        float best = tmax;
        for (final Obj o : objects) {
            final Hit h = o.hit(ray, o, tmin, best);
            if (h.hits() && h.getParameter() < best) {
                nearest = h;
                best = h.getParameter();
            }
        }
        return nearest;
    }

    @Override
    public List<Obj> getObjects() {
        return objects;
    }
}
