package raytracer.sampling;

/**
 * Where the course casts a pixel's samples, in image fractions. With s = superSample, sample (i, j)
 * of pixel (x, y) lies at ((x + (i − s/2)/s) / xRes, (y + (j − s/2)/s) / yRes), i, j = 0 … s−1: the
 * grid starts half a pixel up and left of the pixel's corner.
 *
 * <p>The positions are not evaluated from that formula but accumulated in float exactly as the
 * course's renderer does, starting at the work unit's corner: pixel steps of 1/xRes added to
 * sx/xRes, sample steps of 1/(xRes·s) added to the pixel's first sample. Samples that fall exactly
 * on a checkerboard edge (whole rows of the course picture do) land on the side this rounding
 * decides, so only the same arithmetic, with the course's 16-pixel work units, reproduces the
 * course's picture.
 */
public final class SampleGrid {

    private final int superSample;
    private final float dx, dy, sdx, sdy, startX;
    private float bx, by;

    /** The grid of the work unit whose top-left pixel is (sx, sy), positioned at that pixel. */
    public SampleGrid(final int xRes, final int yRes, final int superSample, final int sx, final int sy) {
        this.superSample = superSample;
        this.dx = 1.0f / xRes;
        this.dy = 1.0f / yRes;
        this.sdx = dx / superSample;
        this.sdy = dy / superSample;
        this.startX = sx * dx;
        this.bx = startX;
        this.by = sy * dy;
    }

    /** The x position of sample column i of the current pixel. */
    public float x(final int i) {
        return advance(bx - superSample / 2.0f * sdx, sdx, i);
    }

    /** The y position of sample row j of the current pixel. */
    public float y(final int j) {
        return advance(by - superSample / 2.0f * sdy, sdy, j);
    }

    /** Moves to the next pixel in the row. */
    public void nextPixel() {
        bx += dx;
    }

    /** Moves to the first pixel of the next row of the work unit. */
    public void nextRow() {
        bx = startX;
        by += dy;
    }

    /** start + step added k times, in float, as the course's loop sums it. */
    private static float advance(float start, final float step, final int k) {
        for (int n = 0; n < k; n++)
            start += step;
        return start;
    }
}
