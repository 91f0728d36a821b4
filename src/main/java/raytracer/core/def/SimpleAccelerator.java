package raytracer.core.def;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.math.Ray;

/** A plain list of objects, searched linearly for the nearest hit; its box is {@link BBox#INF}. */
public class SimpleAccelerator extends Accelerator {

    private final List<Obj> objects = new ArrayList<>();

    public SimpleAccelerator() {
    }

    @Override
    public BBox bbox() {
        return BBox.INF;
    }

    @Override
    public void add(final Obj obj) {
        if (obj == null)
            throw new IllegalArgumentException("cannot add a null object to a SimpleAccelerator");
        objects.add(obj);
    }

    /** The objects, in the order they were added (read-only). */
    public List<Obj> getObjects() {
        return Collections.unmodifiableList(objects);
    }

    @Override
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return NearestHit.among(objects, ray, obj, tmin, tmax);
    }
}
