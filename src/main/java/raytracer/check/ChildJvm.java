package raytracer.check;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import raytracer.check.course.Catalog;
import raytracer.check.course.CheckProcess;
import raytracer.check.course.Protocol;
import raytracer.check.course.Status;
import raytracer.check.course.Verdict;
import raytracer.sandbox.SandboxProcess;
import raytracer.sandbox.StuckThreads;

/**
 * Runs checks in a sandbox JVM ({@link SandboxProcess}) on a submission's classes, so that nothing the
 * submission does (exit, overflow its stack, exhaust its memory, never return, print verdicts of its
 * own) reaches this JVM or its verdicts. The sandbox runs the checks one after the other, each in a
 * fresh class loader; when one overruns its time, the sandbox is asked where the submission's code
 * is, then ended with every process it started, that check gets its result, and a fresh sandbox goes on
 * with the rest; likewise when a check leaves threads running or the JVM dies under it.
 */
final class ChildJvm {

    /** Memory of the check JVM: enough for the 200,000-triangle model as the course's objects. */
    private static final String MAX_HEAP = "1g";
    /** Time for a JVM to start before its first check; not charged to that check. */
    private static final long STARTUP_NANOS = TimeUnit.SECONDS.toNanos(30);
    /** How long the sandbox may take to say where a check that ran out of time is. */
    private static final long WHERE_NANOS = TimeUnit.SECONDS.toNanos(5);

    /** What the sandbox runs the checks on: everything but the entry and the check names. */
    record Target(Path submission, Map<String, String> notCompiled, List<Path> readable, boolean confined) {
    }

    private final Target target;
    private final long timeoutNanos;
    private final boolean scaled;
    private final List<String> setup;
    private final Path directory;
    /** System.nanoTime() after which no check may run on, or Long.MAX_VALUE. */
    private final long deadline;
    /** Each check's time from its start to its verdict, as this JVM saw it. */
    private final Map<String, Double> seconds = new LinkedHashMap<>();
    /** Lines that looked like the protocol's but that the sandbox did not sign. */
    private final List<String> forged = new ArrayList<>();

    /**
     * @param setup     the arguments {@link CheckProcess} takes
     * @param directory the checks' working directory, made empty for them: submitted code may write
     *                  there and nowhere else, and it is deleted afterwards
     * @param deadline  System.nanoTime() at which every check still to run is out of time (Long.MAX_VALUE: never)
     */
    ChildJvm(final Target target, final double timeoutSeconds, final List<String> setup, final Path directory,
            final long deadline) {
        this(target, timeoutSeconds, true, setup, directory, deadline);
    }

    /** @param scaled whether each check's limit is timeoutSeconds times its scale, or timeoutSeconds itself */
    ChildJvm(final Target target, final double timeoutSeconds, final boolean scaled, final List<String> setup,
            final Path directory, final long deadline) {
        this.target = target;
        this.timeoutNanos = (long) (timeoutSeconds * 1e9);
        this.scaled = scaled;
        this.setup = List.copyOf(setup);
        this.directory = directory;
        this.deadline = deadline;
    }

    /** What the checks run on. */
    Target target() {
        return target;
    }

    /** How long the check took, start to verdict; NaN for one that did not end with a verdict. */
    double seconds(final String name) {
        return seconds.getOrDefault(name, Double.NaN);
    }

    /** The lines that imitated the protocol's, which were ignored. */
    List<String> forged() {
        return List.copyOf(forged);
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

    /** One sandbox for the remaining checks, until they are done or one of them ends it. */
    private void runUntilDone(final Deque<String> remaining, final Map<String, Verdict> results)
            throws IOException, InterruptedException {
        final SandboxProcess.Spec spec = SandboxProcess.Spec.tasks(target.submission(), target.notCompiled(), directory,
                target.readable(), target.confined(), MAX_HEAP, CheckProcess.class.getName() + ".run", setup,
                List.copyOf(remaining));
        try (SandboxProcess child = SandboxProcess.start(spec, null, null)) {
            try {
                loop(child, remaining, results);
            } finally {
                forged.addAll(child.forged());
            }
        }
    }

    private void loop(final SandboxProcess child, final Deque<String> remaining, final Map<String, Verdict> results)
            throws InterruptedException {
        {
            String current = null;
            boolean started = false;
            long startedAt = 0;
            long limit = System.nanoTime() + STARTUP_NANOS + timeout(remaining.peekFirst());
            while (true) {
                final long until = Math.min(limit, deadline);
                final SandboxProcess.Event event = child.next(until - System.nanoTime());
                if (event == null) {
                    outOfTime(child, current != null ? current : remaining.peekFirst(), current != null,
                            started, until == deadline && deadline < limit, remaining, results);
                    return;
                }
                switch (event.kind()) {
                    case "exit" -> {
                        ended(child, current, started, remaining, results);
                        return;
                    }
                    case "done" -> {
                        return;
                    }
                    case "start" -> {
                        started = true;
                        current = event.task();
                        startedAt = System.nanoTime();
                        limit = startedAt + timeout(current);
                        continue;
                    }
                    case "end", "failed" -> {
                        final Verdict v = event.kind().equals("end") ? Protocol.decode(event.text())
                                : new Verdict(Status.ERROR, "the check could not run: " + event.text(), Double.NaN);
                        results.put(event.task(), v);
                        seconds.put(event.task(), (System.nanoTime() - startedAt) / 1e9);
                        remaining.remove(event.task());
                        current = null;
                    }
                    case "left" -> {
                        // The sandbox ends now, so that those threads touch no other check.
                        final Verdict v = results.get(event.task());
                        if (v != null)
                            results.put(event.task(), v.withFigure(v.figure() + "; it left " + event.text()));
                        return;
                    }
                    default -> {
                        // A "stuck" answer that came too late for its check.
                    }
                }
                limit = System.nanoTime() + timeoutNanos;
            }
        }
    }

    /**
     * A check ran out of time (or the JVM did not start, or all checks' time ran out): it is asked where
     * the submission's code is, then ended, and the check gets a time-out that says where.
     */
    private void outOfTime(final SandboxProcess child, final String name, final boolean inCheck, final boolean started,
            final boolean allTime, final Deque<String> remaining, final Map<String, Verdict> results)
            throws InterruptedException {
        if (name == null)
            return;
        remaining.remove(name);
        if (!inCheck) {
            results.put(name, new Verdict(Status.TIMEOUT, allTime ? "time-out: the time for all checks ran out"
                    : started ? "time-out after " + seconds(timeoutNanos) + " between checks"
                            : "the check JVM did not start within " + seconds(STARTUP_NANOS + timeout(name)), Double.NaN));
            return;
        }
        final StuckThreads.Report where = where(child, name);
        final String head = allTime ? "time-out: the time for all checks ran out" : "time-out after " + seconds(timeout(name));
        final boolean mayOnlyBeSlow = where == null || where.kind().mayOnlyBeSlow();
        results.put(name, new Verdict(Status.TIMEOUT, (where == null ? head + " (the check JVM did not say where it was: "
                + "a busy machine?)" : head + ": " + where.text()) + (mayOnlyBeSlow && !allTime
                        ? "; more time: --timeout SECONDS" : ""), Double.NaN).with("mayOnlyBeSlow", mayOnlyBeSlow ? 1 : 0));
    }

    /** Where the sandbox says the check is, or null when it does not answer in time. */
    private static StuckThreads.Report where(final SandboxProcess child, final String name) throws InterruptedException {
        child.askWhere();
        final long until = System.nanoTime() + WHERE_NANOS;
        for (SandboxProcess.Event e = child.next(WHERE_NANOS); e != null; e = child.next(until - System.nanoTime())) {
            if (e.kind().equals("stuck") && e.task().equals(name))
                return StuckThreads.Report.decode(e.text());
            if (e.kind().equals("exit"))
                return null;
        }
        return null;
    }

    /** The sandbox's output ended: it exited under a check, between two, or before the first. */
    private void ended(final SandboxProcess child, final String current, final boolean started,
            final Deque<String> remaining, final Map<String, Verdict> results) throws InterruptedException {
        forged.addAll(child.forged());
        if (current == null && remaining.isEmpty())
            return;
        final Integer code = child.exitCode(10, TimeUnit.SECONDS);
        final String status = code == null ? "no status" : "status " + code;
        if (current != null) {
            remaining.remove(current);
            results.put(current, new Verdict(Status.ERROR, "exited with " + status, Double.NaN));
        } else if (started) {
            // Something a finished check left running ended the JVM; the next check is charged, so the run goes on.
            results.put(remaining.removeFirst(),
                    new Verdict(Status.ERROR, "the check JVM exited with " + status + " before the check", Double.NaN));
        } else {
            final String tail = child.errorTail();
            // Not one check started: a fresh JVM would fail the same way, so every remaining check is told why.
            final Verdict died = new Verdict(Status.ERROR, Protocol.oneLine("the check JVM exited with " + status
                    + " before any check" + (tail.isEmpty() ? "" : ": " + tail)), Double.NaN);
            for (final String name : remaining)
                results.put(name, died);
            remaining.clear();
        }
    }

    /** The time limit of the named check: the one for all, times the check's scale. */
    private long timeout(final String name) {
        return (long) (timeoutNanos * (name == null || !scaled ? 1 : Catalog.timeScale(name)));
    }

    private static String seconds(final long nanos) {
        final double s = nanos / 1e9;
        return s == Math.rint(s) ? String.format(Locale.ROOT, "%.0f s", s) : String.format(Locale.ROOT, "%.1f s", s);
    }
}
