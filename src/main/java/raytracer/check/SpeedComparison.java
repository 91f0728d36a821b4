package raytracer.check;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import raytracer.check.course.Status;
import raytracer.check.course.Verdict;

/**
 * The speed checks as a ratio against the project, measured in the same run, each in fresh JVMs for
 * the submission and the project, so that neither is warmed by other work. A verdict is one that noise
 * does not turn: a ratio within {@link #MARGIN} of the limit is measured again (the best of up to
 * {@link #ROUNDS} on each side decides), and a submission that has not finished when the limit times the
 * margin has passed is stopped and fails, the same way every run, rather than timing out at a clock's
 * whim.
 */
final class SpeedComparison {

    /** A ratio this near the limit (either way) is measured again. */
    static final double MARGIN = 1.5;
    /** Measurements of each side at most. */
    static final int ROUNDS = 3;
    /** Times below this are noise; ratios are taken against it at least. */
    private static final double NOISE_SECONDS = 0.02;
    /** Added to the submission's time limit: a JVM's start is no part of what is compared. */
    private static final double SLACK_SECONDS = 2;

    private final ChildJvm.Target submission, project;
    private final List<String> setup;
    private final Path work;
    private final double ownTimeout;
    private final long deadline;
    private final List<String> forged = new ArrayList<>();

    SpeedComparison(final ChildJvm.Target submission, final ChildJvm.Target project, final List<String> setup,
            final Path work, final double ownTimeout, final long deadline) {
        this.submission = submission;
        this.project = project;
        this.setup = setup;
        this.work = work;
        this.ownTimeout = ownTimeout;
        this.deadline = deadline;
    }

    /** The lines the submission printed that imitated the protocol's. */
    List<String> forged() {
        return List.copyOf(forged);
    }

    /** Each named check's verdict, its time set beside the project's. */
    Map<String, Verdict> run(final List<String> names) throws IOException, InterruptedException {
        final Map<String, Verdict> verdicts = new LinkedHashMap<>();
        for (final String name : names)
            verdicts.put(name, compare(name));
        return verdicts;
    }

    private Verdict compare(final String name) throws IOException, InterruptedException {
        Measured own = measure(project, name, ownTimeout, Long.MAX_VALUE);
        if (own.verdict().status() != Status.PASS) {
            final Verdict theirs = measure(submission, name, ownTimeout, deadline).verdict();
            return theirs.withFigure(theirs.figure() + " (project: " + own.verdict().figure() + ")");
        }
        final double limitSeconds = Checker.SLOWER * MARGIN * Math.max(own.wholeSeconds(), NOISE_SECONDS) + SLACK_SECONDS;
        Measured theirs = measure(submission, name, limitSeconds, deadline);
        if (theirs.verdict().status() == Status.TIMEOUT && !theirs.verdict().figure().contains("time for all checks"))
            return stopped(theirs.verdict(), own, limitSeconds);
        if (theirs.verdict().status() != Status.PASS)
            return theirs.verdict().withFigure(theirs.verdict().figure() + " (project " + own.verdict().figure() + ")");
        int rounds = 1;
        while (rounds < ROUNDS && near(ratio(theirs, own))) {
            own = best(own, measure(project, name, ownTimeout, Long.MAX_VALUE));
            theirs = best(theirs, measure(submission, name, limitSeconds, deadline));
            rounds++;
        }
        final double ratio = ratio(theirs, own);
        final String figure = theirs.verdict().figure() + ", project " + own.verdict().figure()
                + String.format(Locale.ROOT, " (%.1f×%s)", ratio, rounds > 1 ? ", best of " + rounds : "");
        final Verdict v = ratio > Checker.SLOWER
                ? Verdict.fail(figure + String.format(Locale.ROOT, ", limit %.0f×", Checker.SLOWER)) : Verdict.pass(figure);
        return v.with("seconds", theirs.verdict().seconds()).with("projectSeconds", own.verdict().seconds())
                .with("ratio", ratio).with("rounds", rounds);
    }

    /** A check that did not end within the limit: slower than the limit allows, whatever noise does. */
    private static Verdict stopped(final Verdict timedOut, final Measured own, final double limitSeconds) {
        final String where = timedOut.figure().replaceFirst("^time-out after [^:]*:?\\s*", "");
        return Verdict.fail(String.format(Locale.ROOT, "not done after %.1f s, more than %.0f× the %.2f s the project "
                + "took for the same check", limitSeconds, Checker.SLOWER * MARGIN, own.wholeSeconds())
                + (where.isEmpty() ? "" : ": " + where)).with("projectSeconds", own.verdict().seconds())
                .with("ratio", limitSeconds / Math.max(own.wholeSeconds(), NOISE_SECONDS));
    }

    private static boolean near(final double ratio) {
        return ratio > Checker.SLOWER / MARGIN && ratio < Checker.SLOWER * MARGIN;
    }

    private static double ratio(final Measured theirs, final Measured own) {
        return theirs.verdict().seconds() / Math.max(own.verdict().seconds(), NOISE_SECONDS);
    }

    private static Measured best(final Measured a, final Measured b) {
        if (b.verdict().status() != Status.PASS)
            return a;
        return b.verdict().seconds() < a.verdict().seconds() ? b : a;
    }

    /** One check's verdict and its whole time, start to verdict, from a fresh JVM. */
    private record Measured(Verdict verdict, double wholeSeconds) {
    }

    private Measured measure(final ChildJvm.Target target, final String name, final double timeout, final long until)
            throws IOException, InterruptedException {
        // The limit is the comparison's own, not a check's scaled one.
        final ChildJvm jvm = new ChildJvm(target, timeout, false, setup,
                work.resolve(target.submission() == null ? "project-cwd" : "impl-cwd"), until);
        final Verdict v = jvm.run(List.of(name)).get(name);
        forged.addAll(jvm.forged());
        return new Measured(v, jvm.seconds(name));
    }
}
