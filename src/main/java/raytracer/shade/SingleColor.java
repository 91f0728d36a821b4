package raytracer.shade;

import raytracer.core.Hit;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.math.Color;

/** Shades every hit with one colour. */
public class SingleColor implements Shader {

    private final Color color;

    public SingleColor(final Color color) {
        this.color = color;
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        return color;
    }

    @Override
    public String toString() {
        return "SingleColor" + color;
    }
}
