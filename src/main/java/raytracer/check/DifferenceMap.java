package raytracer.check;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

/**
 * Where a submission's picture differs from the expected one, made to be read: the expected picture in
 * grey where they agree; a differing pixel coloured by which way and how far its worst channel is off
 * (warm where it is brighter than expected, cool where darker, faint up to the levels the fidelity
 * check tolerates, strong above); few differences each boxed so that a single pixel is found at a
 * glance; and a legend below. Beside it, the worst regions enlarged, yours, expected and the
 * difference side by side.
 */
final class DifferenceMap {

    /** A differing pixel: where, and by how many levels its worst channel is off (positive: brighter than expected). */
    record Pixel(int x, int y, int levels) {
        @Override
        public String toString() {
            return "(" + x + ", " + y + ") " + (levels > 0 ? "+" : "") + levels;
        }
    }

    private static final int TOLERATED = Checker.PIXEL_LEVELS;
    /** Differing pixels up to this many are each boxed. */
    private static final int MARKED = 400;
    /** The boxes' cell, in pixels: differences in one cell share a box. */
    private static final int CELL = 8;
    private static final int LEGEND_HEIGHT = 44;
    /** Regions enlarged, their size, and how much. */
    private static final int CROPS = 4, CROP = 24, ZOOM = 8;
    private static final Color MARK = new Color(0x00ff40);

    private DifferenceMap() {
    }

    /** The signed difference of the channel that differs most, yours − expected. */
    static int levels(final int yours, final int expected) {
        int worst = 0;
        for (int shift = 0; shift < 24; shift += 8) {
            final int d = (yours >> shift & 0xff) - (expected >> shift & 0xff);
            if (Math.abs(d) > Math.abs(worst))
                worst = d;
        }
        return worst;
    }

    /**
     * The colour of a difference: for 0, the expected pixel in grey; a difference the check tolerates
     * faint (olive where brighter, teal where darker); a larger one strong, from orange to red where
     * brighter and from azure to blue where darker as it grows.
     */
    static int colour(final int levels, final int expected) {
        if (levels == 0) {
            final int grey = ((expected >> 16 & 0xff) + (expected >> 8 & 0xff) + (expected & 0xff)) / 6;
            return grey << 16 | grey << 8 | grey;
        }
        final int size = Math.abs(levels);
        if (size <= TOLERATED)
            return levels > 0 ? 0x969600 : 0x009696;
        final int green = (int) Math.round(170 * (1 - Math.sqrt((size - TOLERATED) / (255.0 - TOLERATED))));
        return levels > 0 ? 0xff0000 | green << 8 : green << 8 | 0xff;
    }

    /** The differing pixels beyond the tolerance, largest first, at most max of them. */
    static List<Pixel> worst(final int[] yours, final int[] expected, final int width, final int max) {
        final List<Pixel> all = new ArrayList<>();
        for (int i = 0; i < yours.length; i++) {
            final int d = levels(yours[i], expected[i]);
            if (Math.abs(d) > TOLERATED)
                all.add(new Pixel(i % width, i / width, d));
        }
        all.sort(Comparator.comparingInt((Pixel p) -> -Math.abs(p.levels())).thenComparingInt(Pixel::y)
                .thenComparingInt(Pixel::x));
        return all.subList(0, Math.min(max, all.size()));
    }

    /** The map with its legend below. */
    static BufferedImage of(final int[] yours, final int[] expected, final int width, final int height) {
        final BufferedImage map = new BufferedImage(width, height + LEGEND_HEIGHT, BufferedImage.TYPE_INT_RGB);
        int differing = 0;
        for (int i = 0; i < yours.length; i++) {
            final int d = levels(yours[i], expected[i]);
            if (d != 0)
                differing++;
            map.setRGB(i % width, i / width, colour(d, expected[i]));
        }
        final Graphics2D g = map.createGraphics();
        if (differing > 0 && differing <= MARKED)
            markCells(g, yours, expected, width, height);
        legend(g, width, height, differing);
        g.dispose();
        return map;
    }

    /** A box around every cell that holds a differing pixel. */
    private static void markCells(final Graphics2D g, final int[] yours, final int[] expected, final int width,
            final int height) {
        g.setColor(MARK);
        g.setStroke(new BasicStroke(1));
        final boolean[][] cells = new boolean[(height + CELL - 1) / CELL][(width + CELL - 1) / CELL];
        for (int i = 0; i < yours.length; i++)
            if (yours[i] != expected[i])
                cells[i / width / CELL][i % width / CELL] = true;
        for (int cy = 0; cy < cells.length; cy++)
            for (int cx = 0; cx < cells[cy].length; cx++)
                if (cells[cy][cx])
                    g.drawRect(cx * CELL - 3, cy * CELL - 3, CELL + 5, CELL + 5);
    }

    /** The legend: the two ramps, what they mean, and how many pixels differ. */
    private static void legend(final Graphics2D g, final int width, final int top, final int differing) {
        g.setColor(Color.BLACK);
        g.fillRect(0, top, width, LEGEND_HEIGHT);
        final int ramp = Math.min(120, width / 4);
        for (int i = 0; i < ramp; i++) {
            final int levels = 1 + (int) Math.round(254.0 * i * i / ((ramp - 1.0) * (ramp - 1)));
            g.setColor(new Color(colour(levels, 0)));
            g.drawLine(8 + i, top + 6, 8 + i, top + 16);
            g.setColor(new Color(colour(-levels, 0)));
            g.drawLine(8 + i, top + 24, 8 + i, top + 34);
        }
        try {
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
            g.setColor(Color.WHITE);
            final int x = 16 + ramp;
            g.drawString("brighter than expected (1 … 255 levels; faint: up to " + TOLERATED + ")", x, top + 16);
            g.drawString("darker than expected", x, top + 34);
            final String count = String.format(Locale.ROOT, "%,d pixels differ%s", differing,
                    differing > 0 && differing <= MARKED ? ", each in a green box" : "");
            g.drawString(count, Math.max(x + 180, width - 8 - g.getFontMetrics().stringWidth(count)), top + 34);
        } catch (final RuntimeException | Error e) {
            // A Java without fonts draws the ramps alone; the report says what they mean.
        }
    }

    /**
     * The worst regions enlarged, a row each: yours, expected, the difference; null when the pictures
     * are the same. Each crop is centred on one of the largest differences not in a crop already.
     */
    static BufferedImage crops(final int[] yours, final int[] expected, final int width, final int height) {
        final List<Pixel> centres = new ArrayList<>();
        for (final Pixel p : worstAtAll(yours, expected, width))
            if (centres.size() < CROPS && centres.stream().noneMatch(c -> Math.abs(c.x() - p.x()) < CROP
                    && Math.abs(c.y() - p.y()) < CROP))
                centres.add(p);
        if (centres.isEmpty())
            return null;
        final int side = CROP * ZOOM, gap = 6, label = 16;
        final BufferedImage out = new BufferedImage(3 * side + 4 * gap, centres.size() * (side + label + gap) + gap,
                BufferedImage.TYPE_INT_RGB);
        final Graphics2D g = out.createGraphics();
        g.setColor(Color.BLACK);
        g.fillRect(0, 0, out.getWidth(), out.getHeight());
        for (int row = 0; row < centres.size(); row++) {
            final Pixel c = centres.get(row);
            final int x0 = Math.max(0, Math.min(width - CROP, c.x() - CROP / 2));
            final int y0 = Math.max(0, Math.min(height - CROP, c.y() - CROP / 2));
            final int top = gap + row * (side + label + gap) + label;
            for (int y = 0; y < CROP && y0 + y < height; y++)
                for (int x = 0; x < CROP && x0 + x < width; x++) {
                    final int i = (y0 + y) * width + x0 + x;
                    final int[] colours = { yours[i], expected[i], colour(levels(yours[i], expected[i]), expected[i]) };
                    for (int k = 0; k < 3; k++) {
                        g.setColor(new Color(colours[k]));
                        g.fillRect(gap + k * (side + gap) + x * ZOOM, top + y * ZOOM, ZOOM, ZOOM);
                    }
                }
            try {
                g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
                g.setColor(Color.WHITE);
                g.drawString(String.format(Locale.ROOT, "yours, expected, difference: x %d … %d, y %d … %d; worst %s",
                        x0, x0 + CROP - 1, y0, y0 + CROP - 1, c), gap, top - 4);
            } catch (final RuntimeException | Error e) {
                // No fonts: the crops without their captions.
            }
        }
        g.dispose();
        return out;
    }

    /** Every differing pixel, largest difference first. */
    private static List<Pixel> worstAtAll(final int[] yours, final int[] expected, final int width) {
        final List<Pixel> all = new ArrayList<>();
        for (int i = 0; i < yours.length; i++) {
            final int d = levels(yours[i], expected[i]);
            if (d != 0)
                all.add(new Pixel(i % width, i / width, d));
        }
        all.sort(Comparator.comparingInt((Pixel p) -> -Math.abs(p.levels())));
        return all;
    }
}
