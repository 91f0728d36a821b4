package raytracer.core;

import java.util.Collection;

import raytracer.math.Color;
import raytracer.math.Ray;

/** What a renderer needs of a scene. */
public interface Scene {
    Color getBackground();

    Camera getCamera();

    Collection<LightSource> getLightSources();

    /** The nearest hit along the ray at a non-negative distance. */
    Hit hit(Ray ray);
}
