package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.math.Ray;
import raytracer.provenance.Own;

/**
 * A primitive whose geometry a renderer can copy into flat arrays (see {@code raytracer.engine}):
 * it describes itself to a {@link GeometrySink}, and turns an intersection that the shared kernels
 * found into exactly the hit its own {@link #hit} would have returned. A renderer trusts this only of
 * a class that declares the interface itself ({@link Own}), not of a subclass.
 */
public interface FlatPrimitive extends Primitive, Own {

    /**
     * The nearest hit at a distance in [tmin, tmax], as the project's own searches ask for it. It is
     * {@link #hit} for every primitive but the course's triangle, whose {@code hit} compares its
     * barycentric weight with [tmin, tmax], as the course's does, for the code written for the course
     * that calls it; the project's containers and engine compare the distance.
     */
    default Hit hitWithin(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return hit(ray, obj, tmin, tmax);
    }

    /** Describes this primitive's geometry to the sink. */
    void flatten(GeometrySink sink);

    /**
     * The hit on shape number part (counting the shapes in the order {@link #flatten} gave them) for
     * the ray at distance t, with the kernel's surface parameters (u, v) (a triangle's barycentric
     * weights; unused by other shapes), reporting obj.
     */
    Hit hitAt(Ray ray, Obj obj, int part, float t, float u, float v);
}
