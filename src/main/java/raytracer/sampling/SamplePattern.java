package raytracer.sampling;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * Where a pixel's superSample² samples go. All three cover the course's pixel, the square from half
 * a pixel up and left of the pixel's corner ({@link SampleGrid}); only the course's grid puts every
 * sample on the left and upper edge of its cell, so that its mean is shifted by half a cell.
 */
public enum SamplePattern {
    /**
     * The course's regular grid ({@link SampleGrid}), in the course's float arithmetic: the samples
     * where the course's renderer casts them.
     */
    COURSE {
        @Override
        Placement placement(final SamplePositions at, final boolean progressive) {
            final float[] column = new float[at.s], row = new float[at.s];
            final int[][] spread = progressive ? at.spreadCells() : null;
            return (placed, k) -> {
                for (int i = 0; i < at.s; i++) {
                    column[i] = at.grid.x(i);
                    row[i] = at.grid.y(i);
                }
                if (spread == null) {
                    for (int j = 0, n = 0; j < at.s; j++)
                        for (int i = 0; i < at.s; i++, n++)
                            at.inImage(n, column[i], row[j]);
                } else {
                    for (int n = 0; n < spread[0].length; n++)
                        at.inImage(n, column[spread[0][n]], row[spread[1][n]]);
                }
                return at.count();
            };
        }
    },
    /**
     * Stratified jitter: one uniformly random sample in each of the s × s cells. Turns the grid's
     * aliasing into noise, and its expected error on an edge falls as s⁻³ᐟ² instead of s⁻¹.
     */
    JITTER {
        @Override
        Placement placement(final SamplePositions at, final boolean progressive) {
            if (!progressive)
                return (placed, k) -> {
                    final long key = at.pixelKey();
                    // Cell by cell, row by row: neighbouring rays in turn, as on the grid.
                    for (int j = 0, n = 0; j < at.s; j++)
                        for (int i = 0; i < at.s; i++, n++)
                            jitter(at, n, i, j, Hash.at(key, n));
                    return at.count();
                };
            final int[][] spread = at.spreadCells();
            final int n = spread[0].length;
            return new Placement() {
                private long key;
                private int shift;

                @Override
                public int place(final int placed, final int k) {
                    if (placed == 0) {
                        key = at.pixelKey();
                        shift = Hash.below(key, n);
                    }
                    // The spread order, rotated by a random amount per pixel: each sample's cell is then
                    // uniformly distributed, so that every prefix is an unbiased estimate, and still spread.
                    for (int i = placed; i <= k; i++) {
                        final int c = i + shift < n ? i + shift : i + shift - n;
                        jitter(at, i, spread[0][c], spread[1][c], Hash.at(key, i));
                    }
                    return k + 1;
                }
            };
        }

        /** Sample k uniformly in cell (i, j), from the two halves of the hash h. */
        private void jitter(final SamplePositions at, final int k, final int i, final int j, final long h) {
            at.inPixel(k, (i + Hash.unit(h)) / at.s, (j + Hash.secondUnit(h)) / at.s);
        }
    },
    /**
     * Owen-scrambled Sobol points: stratified like jitter at every power of two at once, so that
     * any prefix of the samples (what adaptive sampling takes) is spread over the pixel too.
     */
    SOBOL {
        @Override
        Placement placement(final SamplePositions at, final boolean progressive) {
            final int s = at.s;
            final int[] sobol = OwenSobol.reversedPoints(s * s);
            // With s a power of two, the s² points hold one cell each: taken row by row, as the grid's,
            // unless progressive, where the sequence's own order spreads every prefix.
            final int cellBits = !progressive && s > 1 && Integer.bitCount(s) == 1 ? Integer.numberOfTrailingZeros(s)
                    : 0;
            return new Placement() {
                private int seed0, seed1;

                @Override
                public int place(final int placed, final int k) {
                    if (placed == 0) {
                        final long key = at.pixelKey();
                        seed0 = OwenSobol.seed(Hash.at(key, 0));
                        seed1 = OwenSobol.seed(Hash.at(key, 1));
                    }
                    // Point n is sample n, but where the cells decide the slots: then all at once.
                    final int last = cellBits > 0 ? s * s - 1 : k;
                    for (int n = placed; n <= last; n++) {
                        final int x = OwenSobol.scrambleReversed(sobol[2 * n], seed0),
                                y = OwenSobol.scrambleReversed(sobol[2 * n + 1], seed1);
                        final int slot = cellBits > 0 ? (y >>> (32 - cellBits)) * s + (x >>> (32 - cellBits)) : n;
                        at.inPixel(slot, OwenSobol.unit(x), OwenSobol.unit(y));
                    }
                    return last + 1;
                }
            };
        }
    };

    /**
     * Places the current pixel's samples of one {@link SamplePositions}, as they are asked for: an
     * adaptive pixel takes a few of its s² samples, and a Sobol point costs about as much as a ray.
     */
    @FunctionalInterface
    interface Placement {
        /**
         * Places the samples from placed (those before it are in place, 0 at a new pixel) to at least
         * k, all of them where a pattern places a pixel at once; returns how many are in place then.
         */
        int place(int placed, int k);
    }

    /**
     * The placement of the samples of at's pixels. Not progressive, they come cell by cell, row by
     * row, where the pattern has cells in rows (the grid, jitter, Sobol with s a power of two; other
     * Sobol points in their sequence's order): neighbouring rays in turn trace faster. Progressive,
     * for adaptive sampling, every prefix is spread over the pixel and, for the seeded patterns, an
     * unbiased estimate of it (jitter: a spread order of the cells, rotated at random per pixel;
     * Sobol: the sequence's own order; the grid: the spread order as it is).
     */
    abstract Placement placement(SamplePositions at, boolean progressive);

    /** The name the command line and scene files use. */
    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The pattern of that name, in any case, or an IllegalArgumentException that lists the names. */
    public static SamplePattern byId(final String id) {
        for (final SamplePattern p : values())
            if (p.id().equalsIgnoreCase(id))
                return p;
        throw new IllegalArgumentException("unknown sampler '" + id + "' (" + names() + ")");
    }

    /** The patterns whose samples a seed places: every one but the course's grid. */
    public static List<SamplePattern> seeded() {
        return Arrays.stream(values()).filter(p -> p != COURSE).toList();
    }

    /** The names, for messages: "course, jitter or sobol". */
    public static String names() {
        return listed(List.of(values()), "or");
    }

    /** The patterns' names as a list in words: "jitter and sobol" with conjunction "and". */
    public static String listed(final List<SamplePattern> patterns, final String conjunction) {
        final StringBuilder b = new StringBuilder();
        for (int i = 0; i < patterns.size(); i++)
            b.append(i == 0 ? "" : i == patterns.size() - 1 ? " " + conjunction + " " : ", ")
                    .append(patterns.get(i).id());
        return b.toString();
    }
}
