package raytracer.core;

import java.util.Arrays;

import raytracer.sampling.Hash;
import raytracer.sampling.OwenSobol;

/**
 * The sample positions of each pixel of a work unit, in image fractions, walked pixel by pixel like
 * {@link SampleGrid}: {@link #nextPixel()}, {@link #nextRow()}. For the current pixel,
 * {@link #x(int)} and {@link #y(int)} give sample k = 0 … s²−1.
 *
 * <p>The course's grid keeps the course's order (row by row) and float arithmetic. Jitter and Sobol
 * positions depend only on the seed, the pixel and k, so a render is the same for any thread count
 * and work unit size; their samples come in an order whose every prefix is an unbiased estimate of
 * the pixel (jitter: the cells in a random order per pixel; Sobol: the sequence's own order).
 * With {@code progressive}, the course's grid too is visited in an order that spreads its prefixes
 * (a fixed one, the same for every pixel).
 */
public final class SamplePositions {

    private final SamplePattern pattern;
    /** The seed's key ({@link Hash#pixel}). */
    private final long seedKey;
    private final int s;
    private final double invX, invY;
    private final SampleGrid grid;
    /** The course grid's cell order when progressive, else null (row by row). */
    private final int[] courseOrder;
    private final float[] xs, ys, column, row;
    private final int[] cells;
    /** The plain Sobol points 0 … s²−1 as {@link OwenSobol#reversedPoints}; null for the other patterns. */
    private final int[] sobol;
    private final int startX;
    private int px, py;

    public SamplePositions(final SamplePattern pattern, final long seed, final int xRes, final int yRes,
            final int superSample, final int sx, final int sy, final boolean progressive) {
        this.pattern = pattern;
        this.seedKey = Hash.mix(seed);
        this.invX = 1.0 / xRes;
        this.invY = 1.0 / yRes;
        this.s = superSample;
        this.grid = new SampleGrid(xRes, yRes, superSample, sx, sy);
        this.courseOrder = pattern == SamplePattern.COURSE && progressive ? spreadOrder(superSample) : null;
        this.xs = new float[s * s];
        this.ys = new float[s * s];
        this.column = new float[s];
        this.row = new float[s];
        this.cells = new int[s * s];
        this.sobol = pattern == SamplePattern.SOBOL ? OwenSobol.reversedPoints(s * s) : null;
        this.startX = sx;
        this.px = sx;
        this.py = sy;
        place();
    }

    /** Samples per pixel: s². */
    public int count() {
        return xs.length;
    }

    /** The x position of sample k of the current pixel. */
    public float x(final int k) {
        return xs[k];
    }

    /** The y position of sample k of the current pixel. */
    public float y(final int k) {
        return ys[k];
    }

    public void nextPixel() {
        grid.nextPixel();
        px++;
        place();
    }

    public void nextRow() {
        grid.nextRow();
        px = startX;
        py++;
        place();
    }

    private void place() {
        switch (pattern) {
            case COURSE -> placeGrid();
            case JITTER -> placeJitter();
            case SOBOL -> placeSobol();
        }
    }

    private void placeGrid() {
        for (int i = 0; i < s; i++) {
            column[i] = grid.x(i);
            row[i] = grid.y(i);
        }
        for (int k = 0; k < xs.length; k++) {
            final int cell = courseOrder == null ? k : courseOrder[k];
            xs[k] = column[cell % s];
            ys[k] = row[cell / s];
        }
    }

    private void placeJitter() {
        final long key = Hash.pixel(seedKey, px, py);
        for (int k = 0; k < cells.length; k++)
            cells[k] = k;
        int n = 0;
        for (int k = cells.length - 1; k > 0; k--) {
            final int other = Hash.below(Hash.at(key, n++), k + 1);
            final int c = cells[k];
            cells[k] = cells[other];
            cells[other] = c;
        }
        for (int k = 0; k < cells.length; k++) {
            final int cell = cells[k];
            final long h = Hash.at(key, n++);
            place(k, (cell % s + Hash.unit(h)) / s, (cell / s + Hash.unit(Hash.mix(h))) / s);
        }
    }

    private void placeSobol() {
        final long key = Hash.pixel(seedKey, px, py);
        final int seed0 = OwenSobol.seed(Hash.at(key, 0)), seed1 = OwenSobol.seed(Hash.at(key, 1));
        for (int k = 0; k < xs.length; k++)
            place(k, OwenSobol.scrambledReversed(sobol[2 * k], seed0),
                    OwenSobol.scrambledReversed(sobol[2 * k + 1], seed1));
    }

    /** Sample k at (u, v) in [0, 1)² of the course's pixel, which starts half a pixel up and left. */
    private void place(final int k, final float u, final float v) {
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
