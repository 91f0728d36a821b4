package raytracer.check;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import raytracer.check.course.Status;
import raytracer.image.AtomicFile;

/**
 * A plain-text file per submission that a student reads without the tool: what was graded, what is
 * missing or did not compile (with javac's errors), each check that did not pass with what it found and
 * the sentence of the course it rests on, and what passed.
 */
public final class Feedback {

    private Feedback() {
    }

    /** The file a submission's feedback goes to in the folder: its name, made safe for a file name, .txt. */
    public static Path fileFor(final Path dir, final String submission) {
        return dir.resolve(safeName(submission) + ".txt");
    }

    /** A submission's name as a file name: what a file name should not hold replaced. */
    public static String safeName(final String submission) {
        return submission.replaceAll("[^A-Za-z0-9_.-]", "_");
    }

    /** Writes the submission's feedback into the folder, replacing its file only by a complete one. */
    public static void write(final Path dir, final SubmissionReport r, final CheckReport.Run run) throws IOException {
        Files.createDirectories(dir);
        final byte[] bytes = text(r, run).getBytes(StandardCharsets.UTF_8);
        AtomicFile.write(fileFor(dir, r.name()), out -> out.write(bytes));
    }

    static String text(final SubmissionReport r, final CheckReport.Run run) {
        final StringBuilder b = new StringBuilder("Check of ").append(r.name()).append('\n');
        if (!r.graded())
            return b.append("\nNot graded: ").append(r.outcome().word()).append(": ").append(r.problem()).append('\n')
                    .toString();
        b.append(CheckReport.summary(r.results()).substring("check: ".length())).append('\n');
        final Map<String, Double> points = run.points();
        if (points != null)
            b.append(String.format(Locale.ROOT, "Points: %s of %s%n", CheckReport.number(r.earned(points)),
                    CheckReport.number(BatchReport.possible(points, r))));
        final SubmissionReport.Facts f = r.facts();
        if (!f.missing().isEmpty())
            b.append("\nMissing from your submission: ").append(String.join(", ", f.missing())).append('\n');
        for (final String why : f.notCompiled().values())
            b.append('\n').append(why).append('\n');
        if (!f.compileErrors().isEmpty()) {
            b.append("\nCompile errors (what does not compile is left out, and the checks that need it fail):\n");
            for (final CompileError e : f.compileErrors())
                b.append(e.shown());
        }
        if (!f.frameworkCopies().isEmpty())
            b.append("\nYour copies of framework classes were left out; the course's framework was used: ")
                    .append(String.join(", ", f.frameworkCopies())).append('\n');
        section(b, "What the course asks that did not pass", r.results().stream()
                .filter(x -> x.course() && x.status() != Status.PASS).toList(), "The course");
        section(b, run.strict() ? "Beyond the course, counted in this grading, did not pass"
                : "Beyond the course (shown, not counted), did not pass", r.results().stream()
                .filter(x -> !x.course() && x.status() != Status.PASS).toList(), "It measures");
        final List<String> passed = r.results().stream().filter(x -> x.status() == Status.PASS).map(Result::name).toList();
        if (!passed.isEmpty())
            b.append("\nPassed: ").append(String.join(", ", passed)).append('\n');
        return b.toString();
    }

    private static void section(final StringBuilder b, final String title, final List<Result> results,
            final String basis) {
        if (results.isEmpty())
            return;
        b.append('\n').append(title).append(":\n");
        for (final Result x : results)
            b.append("- ").append(x.name()).append(": ").append(CheckReport.word(x.status())).append("\n  ")
                    .append(x.figure()).append("\n  ").append(basis).append(": ").append(x.basis().text()).append('\n');
    }
}
