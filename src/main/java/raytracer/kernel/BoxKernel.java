package raytracer.kernel;

import raytracer.math.FloatError;

/**
 * The slab test for axis-aligned boxes, made conservative as in Ize ("Robust BVH Ray Traversal",
 * JCGT 2013) and pbrt: each slab's entry distance is moved towards the origin and its exit distance
 * away from it by their rounding error, so a box is never missed when a primitive inside would be
 * hit, even a flat one lying in the slab's plane.
 */
public final class BoxKernel {

    /** Scales a distance away from zero by the error of a subtraction, an inversion and a product. */
    private static final float OUTWARD = 1 + 2 * FloatError.gamma(3);
    /** Scales a distance towards zero by the same error. */
    private static final float INWARD = 1 - 2 * FloatError.gamma(3);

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
        float near = lower(((ix < 0 ? hix : lox) - ox) * ix);
        float far = upper(((ix < 0 ? lox : hix) - ox) * ix);
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        near = lower(((iy < 0 ? hiy : loy) - oy) * iy);
        far = upper(((iy < 0 ? loy : hiy) - oy) * iy);
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        near = lower(((iz < 0 ? hiz : loz) - oz) * iz);
        far = upper(((iz < 0 ? loz : hiz) - oz) * iz);
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        return tmin <= tmax;
    }

    /** A distance no larger than the exact value of the rounded t. */
    private static float lower(final float t) {
        return t * (t > 0 ? INWARD : OUTWARD);
    }

    /** A distance no smaller than the exact value of the rounded t. */
    private static float upper(final float t) {
        return t * (t > 0 ? OUTWARD : INWARD);
    }
}
