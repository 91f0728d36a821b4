package raytracer.shade;

import raytracer.core.Hit;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.math.Color;

/** Shades every hit with one colour. */
// Shader is named although CompilableShader extends it: the course API lists it as a direct interface.
public class SingleColor implements Shader, CompilableShader {

    private final Color color;

    public SingleColor(final Color color) {
        this.color = color;
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        return color;
    }

    @Override
    public <T> T describe(final Parts<T> parts) {
        return parts.color(color);
    }

    @Override
    public String toString() {
        return "SingleColor" + color;
    }
}
