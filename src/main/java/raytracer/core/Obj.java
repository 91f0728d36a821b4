package raytracer.core;

import raytracer.geom.Primitive;
import raytracer.math.Color;

/** Something in a scene: a primitive that knows how to shade its hits. */
public interface Obj extends Primitive {
    Color shade(Hit hit, Trace trace);
}
