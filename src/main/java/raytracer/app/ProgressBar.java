package raytracer.app;

import java.io.PrintStream;
import java.util.Locale;
import java.util.function.LongSupplier;

import raytracer.render.TileRenderer;

/**
 * A one-line progress display (tiles, rays per second, time left), redrawn at most ten times a
 * second, shown when the program talks to a terminal (or when asked to); a silent no-op otherwise.
 */
final class ProgressBar implements TileRenderer.Progress {

    private static final long REDRAW_NANOS = 100_000_000L;
    private static final int WIDTH = 30;

    private final PrintStream out;
    private final LongSupplier rays;
    private final long start;
    private final boolean shown;
    private long lastDraw;
    private boolean drawn, closed;

    private ProgressBar(final PrintStream out, final LongSupplier rays, final long start, final boolean shown) {
        this.out = out;
        this.rays = rays;
        this.start = start;
        this.shown = shown;
    }

    /**
     * A bar on out when wanted and the program talks to a terminal, or anyway when forced (for logs);
     * otherwise silent.
     */
    static ProgressBar create(final boolean wanted, final boolean forced, final PrintStream out, final LongSupplier rays,
            final long start) {
        return new ProgressBar(out, rays, start, wanted && (forced || System.console() != null));
    }

    @Override
    public synchronized void tilesDone(final int done, final int total) {
        final long now = System.nanoTime();
        if (!shown || closed || (now - lastDraw < REDRAW_NANOS && done < total))
            return;
        lastDraw = now;
        drawn = true;
        final double seconds = (now - start) / 1e9;
        final int filled = (int) ((long) WIDTH * done / total);
        final double left = done == 0 ? 0 : seconds * (total - done) / done;
        out.printf(Locale.ROOT, "\r[%s%s] %d/%d tiles, %.1f M rays/s, %.1f s left ", "#".repeat(filled),
                " ".repeat(WIDTH - filled), done, total, rays.getAsLong() / seconds / 1e6,
                left);
        out.flush();
    }

    /** Ends the bar's line, if one was drawn. */
    synchronized void finish() {
        if (drawn)
            out.println();
        drawn = false;
    }

    /** Ends the bar's line and draws no more: the render threads may still report tiles while the process stops. */
    synchronized void close() {
        finish();
        closed = true;
    }
}
