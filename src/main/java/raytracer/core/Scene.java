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

    /**
     * Whether anything lies on the ray closer than distance: the question a shadow ray asks. A
     * scene may answer it faster than {@link #hit} (stopping at the first blocker); by default it
     * asks for the nearest hit.
     */
    default boolean occluded(final Ray ray, final float distance) {
        final Hit h = hit(ray);
        return h.hits() && h.getParameter() < distance;
    }
}
