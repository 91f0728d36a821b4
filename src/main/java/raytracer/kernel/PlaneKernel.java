package raytracer.kernel;

import raytracer.math.Constants;

/**
 * Ray–plane intersection against the plane through s with unit normal n.
 *
 * <p>The distance is n·(s − o) / n·d rather than (dist − n·o) / n·d: the numerator is then the
 * origin's height above the plane, computed from a difference of nearby points instead of a
 * difference of two large dot products, and in double so that s − o is exact.
 */
public final class PlaneKernel {

    private PlaneKernel() {
    }

    /**
     * @return the distance to the plane, if it lies in [tmin, tmax] and the ray is not parallel to
     *         the plane (n·d zero within {@link Constants#EPS}, the course's rule); otherwise NaN
     */
    public static float intersect(final float ox, final float oy, final float oz, final float dx,
            final float dy, final float dz, final float sx, final float sy, final float sz,
            final float nx, final float ny, final float nz, final float tmin, final float tmax) {
        return intersect(dx, dy, dz, nx, ny, nz, height(ox, oy, oz, sx, sy, sz, nx, ny, nz), tmin, tmax);
    }

    /** The origin's height above the plane, n·(s − o): what a search of rays from one origin computes once. */
    public static double height(final float ox, final float oy, final float oz, final float sx, final float sy,
            final float sz, final float nx, final float ny, final float nz) {
        return nx * ((double) sx - ox) + ny * ((double) sy - oy) + nz * ((double) sz - oz);
    }

    /** {@link #intersect(float, float, float, float, float, float, float, float, float, float, float, float, float, float)} given the origin's {@link #height}. */
    public static float intersect(final float dx, final float dy, final float dz, final float nx, final float ny,
            final float nz, final double height, final float tmin, final float tmax) {
        final double cos = (double) nx * dx + (double) ny * dy + (double) nz * dz;
        if (Constants.isZero((float) cos))
            return Float.NaN;
        final float t = (float) (height / cos);
        return t >= tmin && t <= tmax ? t : Float.NaN;
    }
}
