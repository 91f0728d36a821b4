package raytracer.shade;

import raytracer.core.Shader;
import raytracer.math.Color;
import raytracer.math.Constants;
import raytracer.provenance.Own;

/** Creates the course's shaders, rejecting parameters that describe no shader. */
public final class ShaderFactory implements Own {

    private ShaderFactory() {
    }

    /**
     * A checkerboard of squares of side scale in texture space.
     *
     * @throws IllegalArgumentException      if a or b is null, or scale is negative or not finite
     * @throws UnsupportedOperationException if scale is zero with respect to {@code Constants.EPS}, as the
     *                                       course's Javadoc says
     */
    public static Shader createCheckerBoard(final Shader a, final Shader b, final float scale) {
        if (a == null || b == null)
            throw new IllegalArgumentException("a checkerboard needs two shaders, got " + a + " and " + b);
        if (!Float.isFinite(scale))
            throw new IllegalArgumentException("the checkerboard scale " + scale + " is not a finite number");
        if (scale < 0)
            throw new IllegalArgumentException("the checkerboard scale " + scale + " is negative");
        if (Constants.isZero(scale))
            throw new UnsupportedOperationException("a checkerboard of scale " + scale
                    + " (zero within Constants.EPS) has no squares");
        return new CheckerBoard(a, b, scale);
    }

    /**
     * Phong shading of the inner shader's colour; see {@link Phong}.
     *
     * @throws IllegalArgumentException if inner or ambient is null, or a coefficient is negative or
     *                                  not finite (zero is allowed)
     */
    public static Shader createPhong(final Shader inner, final Color ambient, final float diffuse,
            final float specular, final float shininess) {
        if (inner == null)
            throw new IllegalArgumentException("Phong needs an inner shader, got null");
        if (ambient == null)
            throw new IllegalArgumentException("Phong needs an ambient colour, got null");
        requireCoefficient(diffuse, "diffuse");
        requireCoefficient(specular, "specular");
        requireCoefficient(shininess, "shininess");
        return new Phong(inner, ambient, diffuse, specular, shininess);
    }

    private static void requireCoefficient(final float value, final String name) {
        if (!Float.isFinite(value))
            throw new IllegalArgumentException("the Phong " + name + " coefficient " + value
                    + " is not a finite number");
        if (value < 0)
            throw new IllegalArgumentException("the Phong " + name + " coefficient " + value + " is negative");
    }
}
