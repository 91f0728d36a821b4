package raytracer.kernel;

import raytracer.math.FloatError;

/**
 * The slab test for axis-aligned boxes, made conservative as in Ize ("Robust BVH Ray Traversal",
 * JCGT 2013) and pbrt: each slab's entry distance is moved towards the origin and its exit distance
 * away from it by their rounding error, so a box is never missed when a primitive inside would be
 * hit, even a flat one lying in the slab's plane. The widening is relative to the distances, which
 * is the conservative direction for every distance ahead of the origin (tmin ≥ 0).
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
     * meets the box {@code box[b .. b+5]} (min x, y, z, max x, y, z) for some t in [tmin, tmax]. The
     * offsets of the near side per axis come precomputed from the direction's signs:
     * nx = ix &lt; 0 ? 3 : 0, ny = iy &lt; 0 ? 4 : 1, nz = iz &lt; 0 ? 5 : 2; a traversal prepares them
     * once per ray. It stops at the first slab that empties the interval: a course BVH asks every box
     * of its objects, and most say no at once.
     */
    public static boolean hits(final float[] box, final int b, final int nx, final int ny, final int nz,
            final float ox, final float oy, final float oz, final float ix, final float iy, final float iz,
            float tmin, float tmax) {
        float near = (box[b + nx] - ox) * ix * INWARD;
        float far = (box[b + 3 - nx] - ox) * ix * OUTWARD;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        if (tmin > tmax)
            return false;
        near = (box[b + ny] - oy) * iy * INWARD;
        far = (box[b + 5 - ny] - oy) * iy * OUTWARD;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        if (tmin > tmax)
            return false;
        near = (box[b + nz] - oz) * iz * INWARD;
        far = (box[b + 7 - nz] - oz) * iz * OUTWARD;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        return tmin <= tmax;
    }

    /** What {@link #entry} returns for a box the ray does not meet in the interval. */
    public static final float MISS = Float.POSITIVE_INFINITY;

    /**
     * The distance at which the ray enters the box within [tmin, tmax] (at least tmin), or
     * {@link #MISS}; arguments as for {@link #hits}. A traversal uses it to visit the nearer child first.
     */
    public static float entry(final float[] box, final int b, final int nx, final int ny, final int nz,
            final float ox, final float oy, final float oz, final float ix, final float iy, final float iz,
            float tmin, float tmax) {
        // Comparisons are arranged so that NaN (0 · ∞, a ray in a slab's boundary plane) never
        // narrows the interval: such a slab is treated as containing the ray.
        float near = (box[b + nx] - ox) * ix * INWARD;
        float far = (box[b + 3 - nx] - ox) * ix * OUTWARD;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        near = (box[b + ny] - oy) * iy * INWARD;
        far = (box[b + 5 - ny] - oy) * iy * OUTWARD;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        near = (box[b + nz] - oz) * iz * INWARD;
        far = (box[b + 7 - nz] - oz) * iz * OUTWARD;
        if (near > tmin)
            tmin = near;
        if (far < tmax)
            tmax = far;
        return tmin <= tmax ? tmin : MISS;
    }
}
