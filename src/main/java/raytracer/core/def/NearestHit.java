package raytracer.core.def;

import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.math.Ray;
import raytracer.provenance.Own;

/** The nearest-hit search over a list of objects that the course's accelerators share. */
final class NearestHit {

    private NearestHit() {
    }

    /**
     * The nearest hit among the objects, as the course's SimpleAccelerator searches: each object is
     * asked with the current tmax and itself as the object to report, and a hit is kept only when its
     * distance is below the current tmax, which it then becomes. So of equal distances the earlier
     * object's hit wins, and an object that ignores tmax cannot replace a nearer hit. Distances below
     * tmin are not rejected here; the objects are asked for [tmin, tmax]. An object of the project's
     * own is asked through {@link StandardObj#hitWithin}, which bounds the distance even for the
     * course's triangle (whose {@code hit} bounds a barycentric weight, as the course's does).
     */
    static Hit among(final List<Obj> objects, final Ray ray, final float tmin, float tmax) {
        Hit nearest = Hit.No.get();
        for (final Obj o : objects) {
            final Hit h = o instanceof StandardObj && Own.is(o)
                    ? ((StandardObj) o).hitWithin(ray, tmin, tmax)
                    : o.hit(ray, o, tmin, tmax);
            // The course's search fails here too, with a bare NullPointerException; this one says why.
            if (h == null)
                throw new NullPointerException(o.getClass().getName() + ".hit returned null instead of a Hit: a miss is "
                        + "Hit.No.get()");
            if (h.hits()) {
                final float t = h.getParameter();
                if (t < tmax) {
                    nearest = h;
                    tmax = t;
                }
            }
        }
        return nearest;
    }
}
