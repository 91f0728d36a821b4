package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.math.Ray;
import raytracer.provenance.Own;

/** A primitive with a bounding box that is tested before the primitive itself. */
public abstract class BBoxedPrimitive implements Primitive, Own {

    private BBox bbox;

    /** A primitive without bounds (box {@link BBox#INF}). */
    protected BBoxedPrimitive() {
        this(BBox.INF);
    }

    protected BBoxedPrimitive(final BBox bbox) {
        this.bbox = bbox;
    }

    protected final void setBBox(final BBox bbox) {
        this.bbox = bbox;
    }

    @Override
    public final BBox bbox() {
        return bbox;
    }

    /** Tests the box, then, if it is hit, the primitive. */
    @Override
    public final Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        if (bbox == BBox.INF || bbox.hit(ray, tmin, tmax).hits())
            return hitTest(ray, obj, tmin, tmax);
        return Hit.No.get();
    }

    /** Intersects the ray with the primitive itself; a hit counts only within [tmin, tmax]. */
    public abstract Hit hitTest(Ray ray, Obj obj, float tmin, float tmax);
}
