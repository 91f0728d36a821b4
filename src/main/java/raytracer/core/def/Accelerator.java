package raytracer.core.def;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.Trace;
import raytracer.math.Color;
import raytracer.provenance.Own;

/**
 * A container of objects that finds the nearest hit among them. It is an {@link Obj} so that
 * containers nest, but it is never shaded itself: its hits report the contained object.
 */
public abstract class Accelerator implements Obj, Own {

    public Accelerator() {
    }

    public abstract void add(Obj obj);

    /** Always throws: the hits of an accelerator report the object inside that was hit. */
    @Override
    public Color shade(final Hit hit, final Trace trace) {
        throw new IllegalStateException(getClass().getSimpleName()
                + " is a container and is never shaded; shade the hit's object (hit.get()) instead");
    }
}
