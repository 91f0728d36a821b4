package raytracer.check;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

import raytracer.provenance.Blame;

/**
 * One submission graded from beginning to end: opened (found, unpacked, compiled), checked, and turned
 * into a {@link SubmissionReport}, whatever it holds; nothing a submission does or lacks escapes as an
 * exception, so that a batch always goes on to the next.
 */
public final class Grading {

    /**
     * How to grade: the fidelity check's model and picture (null: the submission's own model, else the
     * bundled ones), the time limits, the checks, where to keep the course scene's pictures (null: not
     * at all), and whether submitted code is confined.
     */
    public record Settings(Path model, Path reference, double timeoutSeconds, double totalSeconds, List<String> checks,
            Path pictures, boolean confined) {

        /** The same settings with the pictures kept elsewhere. */
        public Settings picturesIn(final Path dir) {
            return new Settings(model, reference, timeoutSeconds, totalSeconds, checks, dir, confined);
        }
    }

    private Grading() {
    }

    /** The submission at entry, graded. */
    public static SubmissionReport grade(final String name, final Path entry, final Settings settings)
            throws InterruptedException {
        final long t0 = System.nanoTime();
        try (Submission submission = Submission.open(entry)) {
            final Path model = settings.model() != null ? settings.model() : submission.model();
            final Checker.Graded graded = Checker.run(new Checker.Options(submission, model, settings.reference(),
                    settings.timeoutSeconds(), settings.totalSeconds(), settings.pictures(), settings.confined()),
                    settings.checks());
            return new SubmissionReport(name, SubmissionReport.Outcome.GRADED, null,
                    SubmissionReport.Facts.of(submission, graded.forged()), graded.results(), seconds(t0), graded.pictures());
        } catch (final Submission.NotGradable e) {
            return SubmissionReport.notGraded(name, e.unreadable() ? SubmissionReport.Outcome.UNREADABLE
                    : SubmissionReport.Outcome.NOTHING_TO_GRADE, e.getMessage());
        } catch (final IOException | RuntimeException e) {
            return SubmissionReport.notGraded(name, SubmissionReport.Outcome.BROKE, Blame.describe(e));
        }
    }

    /** The project graded as a submission of its own. */
    public static SubmissionReport project(final Settings settings) throws IOException, InterruptedException {
        final long t0 = System.nanoTime();
        final Checker.Graded graded = Checker.run(new Checker.Options(null, settings.model(), settings.reference(),
                settings.timeoutSeconds(), settings.totalSeconds(), settings.pictures(), settings.confined()),
                settings.checks());
        return new SubmissionReport("this project", SubmissionReport.Outcome.GRADED, null,
                SubmissionReport.Facts.project(graded.forged()), graded.results(), seconds(t0), graded.pictures());
    }

    private static double seconds(final long t0) {
        return (System.nanoTime() - t0) / 1e9;
    }
}
