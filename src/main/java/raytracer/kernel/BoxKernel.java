package raytracer.kernel;

import raytracer.math.FloatError;

/**
 * The slab test for axis-aligned boxes, made conservative as in Ize ("Robust BVH Ray Traversal",
 * JCGT 2013) and pbrt: each slab's far distance is widened by its rounding error, so a box is never
 * missed when the primitive inside would be hit.
 */
public final class BoxKernel {

    /** Relative widening of the far distance: the error of one subtraction and one product. */
    public static final float FAR_SCALE = 1 + 2 * FloatError.gamma(3);

    private BoxKernel() {
    }

    /**
     * Whether the ray o + t·d, given by its origin and the component-wise inverse of its direction,
     * meets the box [lo, hi] for some t in [tmin, tmax].
     */
    public static boolean hits(final float lox, final float loy, final float loz, final float hix,
            final float hiy, final float hiz, final float ox, final float oy, final float oz,
            final float ix, final float iy, final float iz, float tmin, float tmax) {
        // Comparisons are arranged so that NaN (0 · ∞, a ray in a slab's boundary plane) never
        // narrows the interval: such a slab is treated as containing the ray.
        float near = ((ix < 0 ? hix : lox) - ox) * ix;
        float far = ((ix < 0 ? lox : hix) - ox) * ix * FAR_SCALE;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        near = ((iy < 0 ? hiy : loy) - oy) * iy;
        far = ((iy < 0 ? loy : hiy) - oy) * iy * FAR_SCALE;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        near = ((iz < 0 ? hiz : loz) - oz) * iz;
        far = ((iz < 0 ? loz : hiz) - oz) * iz * FAR_SCALE;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        return tmin <= tmax;
    }
}
