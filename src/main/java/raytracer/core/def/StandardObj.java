package raytracer.core.def;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.geom.BBox;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Ray;
import raytracer.provenance.Own;

/**
 * A primitive with a shader; its hits report this object. Equal when the primitives are equal. As
 * in the course, either may be null (a test of hits needs no shader); using what is missing fails.
 */
public class StandardObj implements Obj, Own {

    private final Primitive primitive;
    private final Shader shader;

    public StandardObj(final Primitive primitive, final Shader shader) {
        this.primitive = primitive;
        this.shader = shader;
    }

    /** The shape. */
    public Primitive getPrimitive() {
        return primitive;
    }

    /** The shader. */
    public Shader getShader() {
        return shader;
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        return shader.shade(hit, trace);
    }

    @Override
    public BBox bbox() {
        return primitive.bbox();
    }

    @Override
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return primitive.hit(ray, this, tmin, tmax);
    }

    /**
     * This object's hit as the project's searches ask for it: the distance in [tmin, tmax] (see
     * {@link FlatPrimitive#hitWithin}); for a primitive the project did not write, its own hit.
     */
    public Hit hitWithin(final Ray ray, final float tmin, final float tmax) {
        return primitive instanceof FlatPrimitive && Own.is(primitive)
                ? ((FlatPrimitive) primitive).hitWithin(ray, this, tmin, tmax)
                : primitive.hit(ray, this, tmin, tmax);
    }

    @Override
    public int hashCode() {
        return primitive.hashCode();
    }

    @Override
    public boolean equals(final Object obj) {
        return obj instanceof StandardObj && ((StandardObj) obj).primitive.equals(primitive);
    }

    @Override
    public String toString() {
        return "StandardObj[" + primitive + ", " + shader + "]";
    }
}
