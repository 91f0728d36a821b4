package raytracer.shade;

import raytracer.core.Hit;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.math.Color;
import raytracer.math.Vec2;

/** The course's checkerboard: x = floor(u/s) + floor(v/s), even the first shader, odd the second. */
class CheckerBoard implements Shader {

    private final Shader a, b;
    private final float scale;

    CheckerBoard(final Shader a, final Shader b, final float scale) {
        this.a = a;
        this.b = b;
        this.scale = scale;
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        final Vec2 uv = hit.getUV();
        final int x = (int) Math.floor(uv.x() / scale) + (int) Math.floor(uv.y() / scale);
        return (x % 2 == 0 ? a : b).shade(hit, trace);
    }
}
