package raytracer.sampling;

import java.util.Arrays;

/**
 * The sample positions of each pixel of a work unit, in image fractions, walked pixel by pixel like
 * {@link SampleGrid}: {@link #nextPixel()}, {@link #nextRow()}. For the current pixel,
 * {@link #x(int)} and {@link #y(int)} give sample k = 0 … s²−1.
 *
 * <p>The course's grid keeps the course's order (row by row) and float arithmetic. Jitter and Sobol
 * positions depend only on the seed, the pixel and k, so a render is the same for any thread count
 * and work unit size. They come cell by cell, row by row, as the grid's do (neighbouring rays in
 * turn trace faster), except with {@code progressive}, for adaptive sampling: then every prefix of
 * the samples is spread over the pixel and, for jitter and Sobol, an unbiased estimate of it
 * (jitter: a spread order of the cells, rotated at random per pixel; Sobol: the sequence's own
 * order; the course's grid: the spread order as it is).
 */
public final class SamplePositions {

    private final SamplePattern pattern;
    /** The seed's key ({@link Hash#pixel}). */
    private final long seedKey;
    private final int s;
    private final double invX, invY;
    private final SampleGrid grid;
    /**
     * When progressive (course grid, jitter), the cells in an order that spreads every prefix, as
     * column and row; else null (row by row).
     */
    private final int[] spreadColumn, spreadRow;
    /** log₂ s for Sobol points placed row by row (s a power of two, not progressive), else 0. */
    private final int cellBits;
    private final float[] xs, ys, column, row;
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
        final int[] order = progressive && pattern != SamplePattern.SOBOL ? spreadOrder(superSample) : null;
        this.spreadColumn = order == null ? null : new int[order.length];
        this.spreadRow = order == null ? null : new int[order.length];
        for (int k = 0; order != null && k < order.length; k++) {
            spreadColumn[k] = order[k] % superSample;
            spreadRow[k] = order[k] / superSample;
        }
        this.cellBits = pattern == SamplePattern.SOBOL && !progressive && superSample > 1
                && Integer.bitCount(superSample) == 1 ? Integer.numberOfTrailingZeros(superSample) : 0;
        this.xs = new float[s * s];
        this.ys = new float[s * s];
        this.column = new float[s];
        this.row = new float[s];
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
            default -> throw new IllegalStateException("no placement for the " + pattern.id() + " sampler");
        }
    }

    private void placeGrid() {
        for (int i = 0; i < s; i++) {
            column[i] = grid.x(i);
            row[i] = grid.y(i);
        }
        if (spreadColumn == null) {
            for (int j = 0, k = 0; j < s; j++)
                for (int i = 0; i < s; i++, k++) {
                    xs[k] = column[i];
                    ys[k] = row[j];
                }
            return;
        }
        for (int k = 0; k < xs.length; k++) {
            xs[k] = column[spreadColumn[k]];
            ys[k] = row[spreadRow[k]];
        }
    }

    private void placeJitter() {
        final long key = Hash.pixel(seedKey, px, py);
        if (spreadColumn == null) {
            // Cell by cell, row by row: neighbouring rays in turn, as on the grid.
            for (int j = 0, k = 0; j < s; j++)
                for (int i = 0; i < s; i++, k++)
                    jitter(k, i, j, Hash.at(key, k));
            return;
        }
        // The spread order, rotated by a random amount per pixel: each sample's cell is then
        // uniformly distributed, so that every prefix is an unbiased estimate, and still spread.
        final int n = spreadColumn.length, shift = Hash.below(key, n);
        for (int k = 0; k < n; k++) {
            final int at = k + shift < n ? k + shift : k + shift - n;
            jitter(k, spreadColumn[at], spreadRow[at], Hash.at(key, k));
        }
    }

    /** Sample k uniformly in cell (i, j), from the two halves of the hash h. */
    private void jitter(final int k, final int i, final int j, final long h) {
        place(k, (i + Hash.unit(h)) / s, (j + Hash.secondUnit(h)) / s);
    }

    private void placeSobol() {
        final long key = Hash.pixel(seedKey, px, py);
        final int seed0 = OwenSobol.seed(Hash.at(key, 0)), seed1 = OwenSobol.seed(Hash.at(key, 1));
        for (int k = 0; k < xs.length; k++) {
            final int x = OwenSobol.scrambleReversed(sobol[2 * k], seed0),
                    y = OwenSobol.scrambleReversed(sobol[2 * k + 1], seed1);
            // With s a power of two, the s² points hold one cell each: taken row by row, as the grid's.
            final int slot = cellBits > 0 ? (y >>> (32 - cellBits)) * s + (x >>> (32 - cellBits)) : k;
            place(slot, OwenSobol.unit(x), OwenSobol.unit(y));
        }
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
