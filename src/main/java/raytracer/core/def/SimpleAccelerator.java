package raytracer.core.def;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.math.Ray;
import raytracer.provenance.Own;

/**
 * A plain list of objects, searched linearly for the nearest hit ({@link NearestHit}: of equal
 * distances the earlier object wins); its box is {@link BBox#INF}. As in the course, it takes any
 * object, null too (a search then fails).
 */
public class SimpleAccelerator extends Accelerator implements Own {

    private final List<Obj> objects = new ArrayList<>();

    public SimpleAccelerator() {
    }

    @Override
    public BBox bbox() {
        return BBox.INF;
    }

    @Override
    public void add(final Obj obj) {
        objects.add(obj);
    }

    /** The objects, in the order they were added (read-only). */
    public List<Obj> getObjects() {
        return Collections.unmodifiableList(objects);
    }

    @Override
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return NearestHit.among(objects, ray, tmin, tmax);
    }
}
