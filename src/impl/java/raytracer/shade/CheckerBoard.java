package raytracer.shade;

import raytracer.core.Hit;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.kernel.ShadingKernel;
import raytracer.math.Color;
import raytracer.math.Vec2;

/** Alternates two shaders in squares of side scale over the hit's texture coordinates. */
class CheckerBoard implements CompilableShader {

    private final Shader a, b;
    private final float scale;

    CheckerBoard(final Shader a, final Shader b, final float scale) {
        this.a = a;
        this.b = b;
        this.scale = scale;
    }

    /** a where ⌊u/scale⌋ + ⌊v/scale⌋ is even, b where it is odd. */
    @Override
    public Color shade(final Hit hit, final Trace trace) {
        final Vec2 uv = hit.getUV();
        return (ShadingKernel.evenSquare(uv.x(), uv.y(), scale) ? a : b).shade(hit, trace);
    }

    @Override
    public <T> T describe(final Parts<T> parts) {
        return parts.checkerBoard(a, b, scale);
    }

    @Override
    public String toString() {
        return "CheckerBoard[" + a + ", " + b + ", scale " + scale + "]";
    }
}
