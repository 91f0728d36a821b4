package raytracer.engine;

import raytracer.core.Hit;
import raytracer.core.Trace;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Ray;

/**
 * A primitive that is not an object, placed directly in a scene (the course allows it). It is
 * searched like an object and reports what it reports; it cannot be shaded, as in the course.
 */
final class BareObj implements Obj {

    private final Primitive primitive;

    BareObj(final Primitive primitive) {
        this.primitive = primitive;
    }

    @Override
    public BBox bbox() {
        return primitive.bbox();
    }

    @Override
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return primitive.hit(ray, obj, tmin, tmax);
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        throw new IllegalStateException(primitive + " is a primitive without a shader; wrap it in a StandardObj");
    }
}
