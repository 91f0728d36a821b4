package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.math.Ray;

/** A geometric shape a ray can hit. */
public interface Primitive {
    BBox bbox();

    /**
     * Intersects the ray with this primitive; a hit counts only if its distance lies in
     * [tmin, tmax].
     *
     * @param obj the object the returned hit reports as hit
     */
    Hit hit(Ray ray, Obj obj, float tmin, float tmax);
}
