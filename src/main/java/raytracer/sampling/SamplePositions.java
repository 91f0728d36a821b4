package raytracer.sampling;

import java.util.Arrays;

/**
 * The sample positions of each pixel of a work unit, in image fractions, walked pixel by pixel like
 * {@link SampleGrid}: {@link #nextPixel()}, {@link #nextRow()}. For the current pixel,
 * {@link #x(int)} and {@link #y(int)} give sample k = 0 … s²−1, placed by the pattern (see
 * {@link SamplePattern}, which also says in which order). The course's grid keeps the course's
 * order and float arithmetic; the seeded patterns' positions depend only on the seed, the pixel and
 * k, so a render is the same for any thread count and work unit size.
 */
public final class SamplePositions {

    /** The seed's key ({@link Hash#pixel}). */
    private final long seedKey;
    final int s;
    private final double invX, invY;
    final SampleGrid grid;
    private final float[] xs, ys;
    private final SamplePattern.Placement placement;
    private final int startX;
    private int px, py;
    /** Samples of the current pixel in place: the first ones asked for place them. */
    private int placed;

    public SamplePositions(final SamplePattern pattern, final long seed, final int xRes, final int yRes,
            final int superSample, final int sx, final int sy, final boolean progressive) {
        this.seedKey = Hash.mix(seed);
        this.invX = 1.0 / xRes;
        this.invY = 1.0 / yRes;
        this.s = superSample;
        this.grid = new SampleGrid(xRes, yRes, superSample, sx, sy);
        this.xs = new float[s * s];
        this.ys = new float[s * s];
        this.startX = sx;
        this.px = sx;
        this.py = sy;
        this.placement = pattern.placement(this, progressive);
    }

    /** The cells in an order that spreads every prefix ({@link #spreadOrder}), as columns and rows. */
    int[][] spreadCells() {
        final int[] order = spreadOrder(s);
        final int[][] cells = new int[2][order.length];
        for (int k = 0; k < order.length; k++) {
            cells[0][k] = order[k] % s;
            cells[1][k] = order[k] / s;
        }
        return cells;
    }

    /** The current pixel's key for the seeded patterns' hashes. */
    long pixelKey() {
        return Hash.pixel(seedKey, px, py);
    }

    /** Sample k of the current pixel at image fractions (x, y). */
    void inImage(final int k, final float x, final float y) {
        xs[k] = x;
        ys[k] = y;
    }

    /** Samples per pixel: s². */
    public int count() {
        return xs.length;
    }

    /** The x position of sample k of the current pixel. */
    public float x(final int k) {
        if (k >= placed)
            placed = placement.place(placed, k);
        return xs[k];
    }

    /** The y position of sample k of the current pixel. */
    public float y(final int k) {
        if (k >= placed)
            placed = placement.place(placed, k);
        return ys[k];
    }

    public void nextPixel() {
        grid.nextPixel();
        px++;
        placed = 0;
    }

    public void nextRow() {
        grid.nextRow();
        px = startX;
        py++;
        placed = 0;
    }

    /** Sample k at (u, v) in [0, 1)² of the course's pixel, which starts half a pixel up and left. */
    void inPixel(final int k, final float u, final float v) {
        xs[k] = (float) ((px - 0.5 + u) * invX);
        ys[k] = (float) ((py - 0.5 + v) * invY);
    }

    /**
     * The cells of an s × s grid in an order whose prefixes spread over it: by the bit-reversed
     * Morton code of the cell's place in the smallest power-of-two grid that holds it.
     */
    static int[] spreadOrder(final int s) {
        final int bits = 32 - Integer.numberOfLeadingZeros(Math.max(1, s - 1));
        final long[] keyed = new long[s * s];
        for (int c = 0; c < keyed.length; c++) {
            final int i = c % s, j = c / s;
            long morton = 0;
            for (int b = 0; b < bits; b++)
                morton |= ((long) (i >> b & 1) << (2 * b)) | ((long) (j >> b & 1) << (2 * b + 1));
            final long reversed = Long.reverse(morton) >>> (64 - 2 * Math.max(1, bits));
            keyed[c] = reversed << 32 | c;
        }
        Arrays.sort(keyed);
        final int[] order = new int[keyed.length];
        for (int k = 0; k < order.length; k++)
            order[k] = (int) keyed[k];
        return order;
    }
}
