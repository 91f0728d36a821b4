package raytracer.kernel;

import raytracer.math.Color;

/**
 * The course's shaders in plain numbers, one implementation shared by the project's shader classes
 * and the engine: the checkerboard's choice of square, Phong's terms for one light and an image
 * texture's colour, in the course's float operations and order, clamped wherever the course makes a
 * {@code Color}.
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

    /**
     * The colour of an image texture at texture coordinates (u, v), times a tint, clamped as a
     * {@code Color} is, into out[0 .. 2]. The image repeats in both directions (u and v wrap around:
     * only their fractional parts count), v = 0 is its bottom row and v = 1 its top, as OBJ's
     * {@code vt} have it, and the colour is interpolated bilinearly between the centres of the four
     * nearest texels (across the image's edges too, where it wraps).
     *
     * @param texels the image row by row from the top, each texel 0xRRGGBB
     */
    public static void texture(final int[] texels, final int width, final int height, final float u, final float v,
            final float tintR, final float tintG, final float tintB, final float[] out) {
        final double x = fraction(u) * width - 0.5, y = (1 - fraction(v)) * height - 0.5;
        final double fx0 = Math.floor(x), fy0 = Math.floor(y);
        final double fx = x - fx0, fy = y - fy0;
        final int x0 = Math.floorMod((int) fx0, width), x1 = x0 + 1 == width ? 0 : x0 + 1;
        final int y0 = Math.floorMod((int) fy0, height), y1 = y0 + 1 == height ? 0 : y0 + 1;
        final int c00 = texels[y0 * width + x0], c10 = texels[y0 * width + x1], c01 = texels[y1 * width + x0],
                c11 = texels[y1 * width + x1];
        final double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
        out[0] = Color.clamp(tintR * mix(c00, c10, c01, c11, 16, w00, w10, w01, w11));
        out[1] = Color.clamp(tintG * mix(c00, c10, c01, c11, 8, w00, w10, w01, w11));
        out[2] = Color.clamp(tintB * mix(c00, c10, c01, c11, 0, w00, w10, w01, w11));
    }

    /** The fractional part of a texture coordinate, in [0, 1); 0 for one that is not finite. */
    private static double fraction(final float t) {
        final double f = t - Math.floor(t);
        return f >= 0 && f < 1 ? f : 0;
    }

    /** One channel (at bit shift) of four texels mixed by the weights, as a fraction of 255. */
    private static float mix(final int c00, final int c10, final int c01, final int c11, final int shift,
            final double w00, final double w10, final double w01, final double w11) {
        return (float) ((w00 * (c00 >> shift & 0xFF) + w10 * (c10 >> shift & 0xFF) + w01 * (c01 >> shift & 0xFF)
                + w11 * (c11 >> shift & 0xFF)) / 255);
    }
}
