package raytracer.app;

import java.io.PrintStream;

/**
 * Says "interrupted" when the process is stopped (Ctrl-C, kill) while a command runs, after ending
 * the progress line, so that the shell's prompt starts on a line of its own and the user knows the
 * picture was not written. Open for as long as the command runs.
 */
final class Interruption implements AutoCloseable {

    private final PrintStream err;
    private final Thread hook = new Thread(this::report, "raytracer-interrupted");
    private volatile ProgressBar bar;

    Interruption(final PrintStream err) {
        this.err = err;
        Runtime.getRuntime().addShutdownHook(hook);
    }

    /** The progress line to end if the process is stopped from now on. */
    void showing(final ProgressBar progress) {
        bar = progress;
    }

    private void report() {
        final ProgressBar b = bar;
        if (b != null)
            b.close();
        err.println("raytracer: interrupted");
        err.flush();
    }

    @Override
    public void close() {
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (final IllegalStateException e) {
            // The process is stopping already: the hook runs and says so.
        }
    }
}
