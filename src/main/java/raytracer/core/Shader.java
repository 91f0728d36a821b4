package raytracer.core;

import raytracer.math.Color;

/** Computes the colour of a hit. */
public interface Shader {
    Color shade(Hit hit, Trace trace);
}
