package raytracer.core;

import raytracer.math.Ray;

/** Turns image positions into primary rays. */
public interface Camera {
    /**
     * Returns the ray through the image position (x, y), both fractions of the image in [0, 1]
     * with (0, 0) the top-left corner.
     */
    Ray cast(float x, float y);
}
