package raytracer.kernel;

import raytracer.math.Color;

/**
 * The course's shaders in plain numbers, one implementation shared by the project's shader classes
 * and the engine: the checkerboard's choice of square and Phong's terms for one light, in the
 * course's float operations and order, clamped wherever the course makes a {@code Color}.
 */
public final class ShadingKernel {

    private ShadingKernel() {
    }

    /** Whether (u, v) lies in an even square of side scale (⌊u/scale⌋ + ⌊v/scale⌋ even): the checkerboard's first shader. */
    public static boolean evenSquare(final float u, final float v, final float scale) {
        final long square = (long) Math.floor(u / scale) + (long) Math.floor(v / scale);
        return (square & 1) == 0;
    }

    /**
     * Adds one unblocked light's Phong terms to the colour c (r, g, b):
     * (c_L·c_inner)·k_d·(n·l) and c_L·k_s·max(0, r·l)^shininess, as the course's
     * {@code c.add(lc.mul(base).scale(kd·cos))} and {@code c.add(lc.scale(ks·pow(max(0, rl), shininess)))}.
     *
     * @param diffuseCos k_d·(n·l), the diffuse factor times the cosine at the surface
     * @param rl         r·l, the mirrored view direction against the direction to the light
     */
    public static void addPhongLight(final float[] c, final float br, final float bg, final float bb,
            final float lr, final float lg, final float lb, final float diffuseCos, final float specular,
            final float shininess, final float rl) {
        c[0] = Color.clamp(c[0] + Color.clamp(diffuseCos * Color.clamp(lr * br)));
        c[1] = Color.clamp(c[1] + Color.clamp(diffuseCos * Color.clamp(lg * bg)));
        c[2] = Color.clamp(c[2] + Color.clamp(diffuseCos * Color.clamp(lb * bb)));
        // r·l ≤ 0 gives pow(0, shininess), 0 for a positive shininess, and adding 0 changes no
        // channel (but a −0.0 one, to +0.0, which no pixel shows); a NaN still goes through, as it does
        // in the course's Phong.
        if (specular != 0 && (!(rl <= 0) || !(shininess > 0))) {
            final float w = specular * (float) Math.pow(Math.max(0, rl), shininess);
            c[0] = Color.clamp(c[0] + Color.clamp(w * lr));
            c[1] = Color.clamp(c[1] + Color.clamp(w * lg));
            c[2] = Color.clamp(c[2] + Color.clamp(w * lb));
        }
    }
}
