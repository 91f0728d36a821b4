package raytracer.core;

import raytracer.math.Color;
import raytracer.math.Point;

/** A light at a point. */
public interface LightSource {
    Point getLocation();

    Color getColor();
}
