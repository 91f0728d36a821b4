package raytracer.engine;

import raytracer.kernel.SurfaceKernel;

/**
 * The course's perspective camera as numbers: rays from the position through corner + x·across +
 * y·down for image fractions (x, y), the direction computed relative to the look-at point in the
 * course's float operations and order (corner + x·across + y·down − position, then normalised).
 */
public final class PinholeCamera {

    final float px, py, pz;
    private final float[] frame;

    /**
     * @param position the camera position (the rays' origin)
     * @param frame    the position and the image plane's top-left corner relative to the look-at
     *                 point, then the across and down vectors: 12 floats
     */
    public PinholeCamera(final float[] position, final float[] frame) {
        if (position.length != 3 || frame.length != 12)
            throw new IllegalArgumentException("a camera needs 3 position and 12 frame numbers, got "
                    + position.length + " and " + frame.length);
        this.px = position[0];
        this.py = position[1];
        this.pz = position[2];
        this.frame = frame.clone();
    }

    /** Prepares the query with the ray through image fractions (x, y). */
    void cast(final float x, final float y, final Query q) {
        final float[] f = frame;
        final float dx = f[3] + x * f[6] + y * f[9] - f[0];
        final float dy = f[4] + x * f[7] + y * f[10] - f[1];
        final float dz = f[5] + x * f[8] + y * f[11] - f[2];
        final float inv = 1 / SurfaceKernel.length(dx, dy, dz);
        q.set(px, py, pz, inv * dx, inv * dy, inv * dz);
    }
}
