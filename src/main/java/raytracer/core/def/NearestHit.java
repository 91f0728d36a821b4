package raytracer.core.def;

import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.math.Ray;

/** The nearest-hit search over a list of objects that the course's accelerators share. */
final class NearestHit {

    private NearestHit() {
    }

    /**
     * The nearest hit among the objects in [tmin, tmax]. Each found hit shrinks the interval, so
     * later objects are only tested for something nearer.
     */
    static Hit among(final List<Obj> objects, final Ray ray, final Obj obj, final float tmin, float tmax) {
        Hit nearest = Hit.No.get();
        for (final Obj o : objects) {
            final Hit h = o.hit(ray, obj, tmin, tmax);
            if (h.hits()) {
                nearest = h;
                tmax = h.getParameter();
            }
        }
        return nearest;
    }
}
