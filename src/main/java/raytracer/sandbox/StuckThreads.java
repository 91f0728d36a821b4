package raytracer.sandbox;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadInfo;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.function.Predicate;

/**
 * Where a task that ran out of time is: its threads sampled a few times, each described by the frames of
 * the submission's code it is in, so that a time-out names the line ("your code loops at BVH.buildBVH
 * (BVH.java:57)") and says whether the code is stuck (the same line in every sample, waiting with
 * nothing else running, a deadlock) or busy with work that moves (it may only be slow).
 */
public final class StuckThreads {

    /** What the samples show. */
    public enum Kind {
        /** Two or more threads wait for locks the others hold. */
        DEADLOCK,
        /** The submission's code waits (a lock, a future, a join) and none of it runs. */
        WAITS,
        /** The submission's code runs at the same line in every sample: a loop that does not end, or very slow work there. */
        LOOPS,
        /** The submission's code runs and moves between lines: it may only be slow. */
        BUSY,
        /** No thread is in the submission's code: the time went to the tool's own work. */
        ELSEWHERE;

        /** Whether more time could end the task: the code moves, or the time was the tool's. */
        public boolean mayOnlyBeSlow() {
            return this == BUSY || this == ELSEWHERE;
        }
    }

    /** The samples' verdict and its sentence. */
    public record Report(Kind kind, String text) {
        /** "KIND text", one line, for the protocol. */
        public String encode() {
            return kind + " " + text;
        }

        public static Report decode(final String line) {
            final int space = line.indexOf(' ');
            return new Report(Kind.valueOf(space < 0 ? line : line.substring(0, space)),
                    space < 0 ? "" : line.substring(space + 1));
        }
    }

    private static final int SAMPLES = 5;
    private static final long INTERVAL_MILLIS = 200;
    /** Frames of one method on a stack beyond which a sample speaks of recursion. */
    private static final int DEEP = 200;

    private StuckThreads() {
    }

    /** "BVH.buildBVH (BVH.java:40)", the first frame of the submission's code on the stack; "" when none is. */
    public static String submissionFrame(final StackTraceElement[] trace, final Predicate<String> submitted) {
        for (final StackTraceElement e : trace)
            if (submitted.test(e.getClassName()))
                return frame(e);
        return "";
    }

    /** "BVH.buildBVH (BVH.java:40)": the simple class name, the method, the file and line. */
    public static String frame(final StackTraceElement e) {
        final String cls = e.getClassName().substring(e.getClassName().lastIndexOf('.') + 1);
        return cls + "." + e.getMethodName() + (e.getFileName() == null ? ""
                : " (" + e.getFileName() + (e.getLineNumber() > 0 ? ":" + e.getLineNumber() : "") + ")");
    }

    /** Samples the group's threads and says where the submission's code is. */
    public static Report sample(final ThreadGroup group, final Predicate<String> submitted) throws InterruptedException {
        final Map<Thread, List<StackTraceElement[]>> traces = new LinkedHashMap<>();
        final Map<Thread, List<Thread.State>> states = new LinkedHashMap<>();
        for (int s = 0; s < SAMPLES; s++) {
            if (s > 0)
                Thread.sleep(INTERVAL_MILLIS);
            for (final Thread t : threads(group)) {
                if (t == Thread.currentThread())
                    continue;
                traces.computeIfAbsent(t, k -> new ArrayList<>()).add(t.getStackTrace());
                states.computeIfAbsent(t, k -> new ArrayList<>()).add(t.getState());
            }
        }
        final Report deadlock = deadlock(submitted);
        if (deadlock != null)
            return deadlock;
        // Threads at the same place are one entry, with their number.
        final Map<String, Integer> running = new LinkedHashMap<>(), waiting = new LinkedHashMap<>();
        Kind kind = null;
        int idle = 0;
        for (final Map.Entry<Thread, List<StackTraceElement[]>> e : traces.entrySet()) {
            final List<StackTraceElement[]> samples = e.getValue();
            final Set<String> tops = new LinkedHashSet<>();
            for (final StackTraceElement[] trace : samples)
                tops.add(submissionFrame(trace, submitted));
            tops.remove("");
            if (tops.isEmpty()) {
                idle++;
                continue;
            }
            final StackTraceElement[] last = samples.get(samples.size() - 1);
            final boolean runs = states.get(e.getKey()).stream().anyMatch(st -> st == Thread.State.RUNNABLE);
            final String where = tops.size() == 1 ? tops.iterator().next() : String.join(", ", tops);
            final String callers = callers(last, submitted);
            if (!runs) {
                waiting.merge(where + " in " + frame(last[0]) + callers, 1, Integer::sum);
                continue;
            }
            final String deep = recursion(last, submitted);
            if (tops.size() == 1) {
                running.merge(where + ", the same line in " + samples.size() + " samples over "
                        + seconds((samples.size() - 1) * INTERVAL_MILLIS) + deep + callers, 1, Integer::sum);
                kind = Kind.LOOPS;
            } else {
                running.merge(where + " in " + samples.size() + " samples" + deep + callers, 1, Integer::sum);
                if (kind == null)
                    kind = Kind.BUSY;
            }
        }
        if (kind == Kind.LOOPS)
            return new Report(kind, "your code loops or is very slow at " + places(running));
        if (kind == Kind.BUSY)
            return new Report(kind, "your code is busy at " + places(running) + ": it may only be slow");
        if (!waiting.isEmpty())
            return new Report(Kind.WAITS, "your code waits at " + places(waiting)
                    + ", and none of it runs" + (idle == 0 ? "" : " (" + count(idle) + (idle == 1 ? " other thread is"
                            : " other threads are") + " idle outside your code)"));
        return new Report(Kind.ELSEWHERE, "no thread was in your code");
    }

    /** "A (B.java:3); and at C (D.java:9) (12 threads)": each place once, with how many threads are there. */
    private static String places(final Map<String, Integer> threadsAt) {
        final List<String> parts = new ArrayList<>();
        threadsAt.forEach((place, n) -> parts.add(place + (n == 1 ? "" : " (" + count(n) + " threads)")));
        return String.join("; and at ", parts.subList(0, Math.min(3, parts.size())))
                + (parts.size() > 3 ? "; and " + count(parts.size() - 3) + " other places" : "");
    }

    private static Report deadlock(final Predicate<String> submitted) {
        final ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        final long[] ids = mx.findDeadlockedThreads();
        if (ids == null)
            return null;
        final List<String> parts = new ArrayList<>();
        for (final ThreadInfo info : mx.getThreadInfo(ids, Integer.MAX_VALUE)) {
            if (info == null)
                continue;
            final String at = submissionFrame(info.getStackTrace(), submitted);
            parts.add("thread '" + info.getThreadName() + "' waits" + (at.isEmpty() ? "" : " at " + at)
                    + " for a lock that '" + info.getLockOwnerName() + "' holds");
        }
        return new Report(Kind.DEADLOCK, "deadlock: " + String.join("; ", parts));
    }

    /** ", called from A.m (A.java:3), B.n (B.java:9)": the next two distinct frames of the submission's code. */
    private static String callers(final StackTraceElement[] trace, final Predicate<String> submitted) {
        final Set<String> frames = new LinkedHashSet<>();
        for (final StackTraceElement e : trace)
            if (submitted.test(e.getClassName()))
                frames.add(frame(e));
        final List<String> list = new ArrayList<>(frames);
        if (list.size() <= 1)
            return "";
        return " (called from " + String.join(", ", list.subList(1, Math.min(3, list.size()))) + ")";
    }

    /** ", in a recursion 12,345 frames deep" when one method of the submission fills much of the stack. */
    private static String recursion(final StackTraceElement[] trace, final Predicate<String> submitted) {
        final Map<String, Integer> byMethod = new LinkedHashMap<>();
        for (final StackTraceElement e : trace)
            if (submitted.test(e.getClassName()))
                byMethod.merge(e.getClassName() + "." + e.getMethodName(), 1, Integer::sum);
        final int most = byMethod.values().stream().mapToInt(Integer::intValue).max().orElse(0);
        return most >= DEEP ? ", in a recursion " + count(most) + " frames deep" : "";
    }

    private static List<Thread> threads(final ThreadGroup group) {
        final Thread[] all = new Thread[group.activeCount() * 2 + 16];
        final int n = group.enumerate(all, true);
        final List<Thread> list = new ArrayList<>();
        for (int i = 0; i < n; i++)
            if (all[i].isAlive())
                list.add(all[i]);
        return list;
    }

    private static String seconds(final long millis) {
        return String.format(Locale.ROOT, "%.1f s", millis / 1000.0);
    }

    static String count(final long n) {
        return String.format(Locale.ROOT, "%,d", n);
    }
}
