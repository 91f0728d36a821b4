package raytracer.shade;

import raytracer.core.Shader;
import raytracer.math.Color;
import raytracer.math.Constants;

/** The course's shader factory with the exceptions its 2023–2024 Javadoc lists. */
public final class ShaderFactory {

    private ShaderFactory() {
    }

    public static Shader createCheckerBoard(final Shader a, final Shader b, final float scale) {
        if (a == null || b == null || Float.isNaN(scale) || Float.isInfinite(scale) || scale < 0)
            throw new IllegalArgumentException("bad checkerboard");
        if (Constants.isZero(scale))
            throw new UnsupportedOperationException("scale zero");
        return new CheckerBoard(a, b, scale);
    }

    public static Shader createPhong(final Shader inner, final Color ambient, final float diffuse, final float specular,
            final float shininess) {
        if (inner == null || ambient == null || !valid(diffuse) || !valid(specular) || !valid(shininess))
            throw new IllegalArgumentException("bad Phong");
        return new Phong(inner, ambient, diffuse, specular, shininess);
    }

    private static boolean valid(final float f) {
        return !Float.isNaN(f) && !Float.isInfinite(f) && f >= 0;
    }
}
