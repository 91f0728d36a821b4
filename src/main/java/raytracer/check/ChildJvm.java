package raytracer.check;

import java.io.BufferedReader;
import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.stream.Collectors;

import raytracer.check.course.CheckProcess;
import raytracer.check.course.Protocol;
import raytracer.check.course.Status;
import raytracer.check.course.Verdict;

/**
 * Runs checks in a separate JVM whose class path starts with the implementation, so that nothing it
 * does (exit, overflow its stack, exhaust its memory, never return) reaches this JVM. The child
 * runs the checks one after the other; when one overruns its time or the child dies under it, the
 * child is killed, that check gets its result, and a fresh child goes on with the rest.
 */
final class ChildJvm {

    /** Memory of the child: enough for the 200,000-triangle model as the course's objects. */
    private static final String MAX_HEAP = "-Xmx1g";
    /** Time for a JVM to start before its first check; not charged to that check. */
    private static final long STARTUP_NANOS = TimeUnit.SECONDS.toNanos(30);
    /** Lines of the child's standard error kept to explain a child that dies before any check. */
    private static final int ERROR_LINES = 3;

    private final String classPath;
    private final long timeoutNanos;
    private final List<String> setup;
    private final Path directory;
    /** System.nanoTime() after which no check may run on, or Long.MAX_VALUE. */
    private final long deadline;
    /** Each check's time from its start to its verdict, as this JVM saw it. */
    private final Map<String, Double> seconds = new LinkedHashMap<>();

    /**
     * @param impl      the implementation's directory or jar, ahead of this program's class path; null
     *                  for this program's own classes
     * @param setup     the arguments {@link CheckProcess} takes before the check names
     * @param directory the child's working directory, made empty for it: submitted code that writes
     *                  files relative to it writes them there, and the check's directory is deleted after
     * @param deadline  System.nanoTime() at which every check still to run is out of time (Long.MAX_VALUE: never)
     */
    ChildJvm(final Path impl, final double timeoutSeconds, final List<String> setup, final Path directory,
            final long deadline) throws IOException {
        final String own = Arrays.stream(System.getProperty("java.class.path").split(File.pathSeparator))
                .map(p -> Path.of(p).toAbsolutePath().toString()).collect(Collectors.joining(File.pathSeparator));
        this.classPath = impl == null ? own : impl.toAbsolutePath() + File.pathSeparator + own;
        this.timeoutNanos = (long) (timeoutSeconds * 1e9);
        this.setup = List.copyOf(setup);
        this.directory = Files.createDirectories(directory);
        this.deadline = deadline;
    }

    /** How long the check took, start to verdict; NaN for one that did not end with a verdict. */
    double seconds(final String name) {
        return seconds.getOrDefault(name, Double.NaN);
    }

    /** The verdicts of the named checks, in their order, each one a result even if its JVM died. */
    Map<String, Verdict> run(final List<String> names) throws IOException, InterruptedException {
        final Map<String, Verdict> results = new LinkedHashMap<>();
        final Deque<String> remaining = new ArrayDeque<>(names);
        while (!remaining.isEmpty()) {
            if (System.nanoTime() >= deadline) {
                for (final String name : remaining)
                    results.put(name, new Verdict(Status.TIMEOUT, "not run: the time for all checks ran out", Double.NaN));
                break;
            }
            runUntilDone(remaining, results);
        }
        return results;
    }

    /** One child for the remaining checks, until they are done or one of them ends the child. */
    private void runUntilDone(final Deque<String> remaining, final Map<String, Verdict> results)
            throws IOException, InterruptedException {
        final List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), MAX_HEAP, "-Djava.awt.headless=true", "-cp", classPath, CheckProcess.class.getName()));
        command.addAll(setup);
        command.addAll(remaining);
        // The child's standard input stays open while this JVM lives: its end tells the child to stop.
        final Process child = new ProcessBuilder(command).directory(directory.toFile()).start();
        final BlockingQueue<Optional<String>> lines = new LinkedBlockingQueue<>();
        final Deque<String> errors = new ArrayDeque<>();
        daemon(() -> readLines(child.getInputStream(), lines::add), "check-protocol");
        daemon(() -> readLines(child.getErrorStream(), line -> {
            synchronized (errors) {
                if (line.isPresent())
                    errors.addLast(line.get());
                if (errors.size() > ERROR_LINES)
                    errors.removeFirst();
            }
        }), "check-errors");
        try {
            String current = null;
            boolean started = false;
            long startedAt = 0;
            long limit = System.nanoTime() + STARTUP_NANOS + timeoutNanos;
            while (true) {
                final long until = Math.min(limit, deadline);
                final Optional<String> line = lines.poll(until - System.nanoTime(), TimeUnit.NANOSECONDS);
                if (line == null) {
                    // Out of time: in a check, before the next one or, all done, in the JVM's exit (the
                    // implementation's shutdown hooks); only the first two cost a check.
                    final String name = current != null ? current : remaining.pollFirst();
                    remaining.remove(name);
                    if (name != null)
                        results.put(name, new Verdict(Status.TIMEOUT, until == deadline && deadline < limit
                                ? "time-out: the time for all checks ran out"
                                : started ? "time-out after " + seconds()
                                        : "the check JVM did not start within " + seconds(STARTUP_NANOS + timeoutNanos),
                                Double.NaN));
                    return;
                }
                if (line.isEmpty()) {
                    ended(child, current, started, remaining, results, errors);
                    return;
                }
                final Protocol.Event event = Protocol.parse(line.get());
                if (event == null || !remaining.contains(event.name()))
                    continue;
                started = true;
                if (event.isStart()) {
                    current = event.name();
                    startedAt = System.nanoTime();
                } else {
                    results.put(event.name(), event.verdict());
                    seconds.put(event.name(), (System.nanoTime() - startedAt) / 1e9);
                    remaining.remove(event.name());
                    current = null;
                }
                limit = System.nanoTime() + timeoutNanos;
            }
        } finally {
            child.destroyForcibly();
            child.waitFor();
            child.getOutputStream().close();
        }
    }

    /** The child's output ended: it exited under a check, between two, or before the first. */
    private static void ended(final Process child, final String current, final boolean started,
            final Deque<String> remaining, final Map<String, Verdict> results, final Deque<String> errors)
            throws InterruptedException {
        if (current == null && remaining.isEmpty())
            return;
        final String status = child.waitFor(10, TimeUnit.SECONDS) ? "status " + child.exitValue() : "no status";
        if (current != null) {
            remaining.remove(current);
            results.put(current, new Verdict(Status.ERROR, "exited with " + status, Double.NaN));
        } else if (started) {
            // Something a finished check left running ended the JVM; the next check is charged, so the run goes on.
            results.put(remaining.removeFirst(),
                    new Verdict(Status.ERROR, "the check JVM exited with " + status + " before the check", Double.NaN));
        } else {
            final String tail;
            synchronized (errors) {
                tail = errors.isEmpty() ? "" : ": " + String.join(" | ", errors);
            }
            // Not one check started: a fresh JVM would fail the same way, so every remaining check is told why.
            final Verdict died = new Verdict(Status.ERROR,
                    Protocol.oneLine("the check JVM exited with " + status + " before any check" + tail), Double.NaN);
            for (final String name : remaining)
                results.put(name, died);
            remaining.clear();
        }
    }

    private String seconds() {
        return seconds(timeoutNanos);
    }

    private static String seconds(final long nanos) {
        final double s = nanos / 1e9;
        return s == Math.rint(s) ? String.format(Locale.ROOT, "%.0f s", s) : String.format(Locale.ROOT, "%.1f s", s);
    }

    /** Passes each line on, then an empty Optional at the end of the stream. */
    private static void readLines(final InputStream in, final Consumer<Optional<String>> sink) {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8))) {
            for (String line = r.readLine(); line != null; line = r.readLine())
                sink.accept(Optional.of(line));
        } catch (final IOException e) {
            // The child was killed while we read: its output simply ends.
        }
        sink.accept(Optional.empty());
    }

    private static void daemon(final Runnable r, final String name) {
        final Thread t = new Thread(r, name);
        t.setDaemon(true);
        t.start();
    }
}
