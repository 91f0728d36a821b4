package raytracer.app;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.stream.Stream;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import raytracer.check.BatchReport;
import raytracer.check.CheckReport;
import raytracer.check.Checker;
import raytracer.check.CompileError;
import raytracer.check.Feedback;
import raytracer.check.Grading;
import raytracer.check.Gradescope;
import raytracer.check.HtmlReport;
import raytracer.check.Points;
import raytracer.check.Result;
import raytracer.check.Submission;
import raytracer.check.SubmissionReport;
import raytracer.check.course.Catalog;
import raytracer.check.course.Check;
import raytracer.check.course.Status;
import raytracer.sandbox.Confinement;
import raytracer.sandbox.Scratch;

/** {@code check [--impl PATH] ...}: grades an implementation of the course API, or the project itself. */
@Command(name = "check", mixinStandardHelpOptions = true, versionProvider = Cli.Version.class,
        description = { "Grades an implementation of the course API, or this project: API, behaviour, robustness, "
                + "fidelity and speed.",
                "Each check runs in a separate JVM with a time limit; the speed checks run this project's classes "
                        + "beside the implementation's, the same way.",
                "Checks of what the course's text and Javadoc ask decide the exit code: 0 when every one passes "
                        + "(skips aside), 1 when one fails, 2 for bad usage; the checks beyond the course are shown "
                        + "and count only with --strict." })
final class CheckCommand implements Callable<Integer> {

    @Parameters(index = "0", arity = "0..1", paramLabel = "PROJECT", description = "a course project folder: its impl "
            + "sources (impl/, src/impl/java or src/) are compiled against this project's framework, and its "
            + "obj/bunny.obj is the course scene's model")
    Path project;
    @Option(names = "--impl", paramLabel = "PATH", description = "compiled classes (a directory or jar) or the sources "
            + "of (some of) the course's classes; they take precedence over this project's (default: this project)")
    Path impl;
    @Option(names = "--model", paramLabel = "FILE", description = "OBJ model of the course scene for the fidelity "
            + "check (default: the project folder's obj/bunny.obj, else the bundled scenes/pebble.obj); its picture "
            + "is compared with this project's own render of it unless --reference says otherwise")
    Path model;
    @Option(names = "--reference", paramLabel = "PNG", description = "the picture the course scene must match "
            + "(default: this project's own render of the model; for the bundled model, "
            + "reference/course-pebble-640x480.png)")
    Path reference;
    @Option(names = "--out", paramLabel = "DIR", description = "keep the course scene's pictures there: "
            + Checker.YOURS + ", " + Checker.EXPECTED + " and " + Checker.DIFFERENCE)
    Path pictures;
    @Option(names = "--json", paramLabel = "FILE", description = "also write the results as JSON ('-': standard "
            + "output, instead of the table); its layout is docs/check-json.md")
    Path json;
    @Option(names = "--csv", paramLabel = "FILE", description = "also write a row per submission as CSV: the course's "
            + "and the other checks' passes, the points, the exit code, and each check's result")
    Path csv;
    @Option(names = "--submissions", paramLabel = "DIR", description = "check every subfolder (sources or classes) or "
            + "jar in DIR, one after the other: a line each, then a table of all")
    Path submissions;
    @Option(names = "--total-timeout", paramLabel = "SECONDS", description = "time for all checks of one "
            + "implementation together; checks not run by then are out of time (default: none)")
    Double totalTimeout;
    @Option(names = "--points", paramLabel = "FILE", description = "points per check: lines 'check-name = points'; "
            + "a passed check earns its points")
    Path points;
    @Option(names = "--strict", description = "let the checks beyond the course (robustness, speed, and behaviour "
            + "the course's text does not ask for) count in the exit code too")
    boolean strict;
    @Option(names = "--sections", paramLabel = "NAMES", description = "only these sections, comma "
            + "separated: api, behaviour, robustness, fidelity, speed (default: all)")
    List<String> sections;
    @Option(names = "--timeout", paramLabel = "SECONDS", defaultValue = "10",
            description = "time limit of each check (default: ${DEFAULT-VALUE})")
    double timeout;
    @Option(names = "--html", paramLabel = "FILE", description = "also write one self-contained HTML report: the "
            + "table with totals, and per submission its pictures, each failing check with the course's sentence, "
            + "compile errors with their source lines")
    Path html;
    @Option(names = "--feedback", paramLabel = "DIR", description = "also write a plain-text file per submission "
            + "into DIR, for the student (NAME.txt)")
    Path feedback;
    @Option(names = "--gradescope", paramLabel = "FILE", description = "also write Gradescope's autograder "
            + "results.json (with --submissions: a folder, NAME.json each); points from --points, else 1 per check of "
            + "the course")
    Path gradescope;
    @Option(names = "--unconfined", description = "run submitted code without the security manager, with your "
            + "rights: it can then write files, open connections and start processes (use a container without "
            + "network); on Java 24 and later, which has none, check runs submissions only with it")
    boolean unconfined;

    private final PrintStream out;

    CheckCommand(final PrintStream out) {
        this.out = out;
    }

    @Override
    public Integer call() throws UsageException, IOException, InterruptedException {
        if (!(timeout > 0) || timeout > 86_400)
            throw new UsageException("--timeout " + seconds(timeout) + ": give a number of seconds above 0 (and at most a day)");
        if (totalTimeout != null && !(totalTimeout > 0))
            throw new UsageException("--total-timeout " + seconds(totalTimeout) + ": give a number of seconds above 0");
        if ((project != null ? 1 : 0) + (impl != null ? 1 : 0) + (submissions != null ? 1 : 0) > 1)
            throw new UsageException("give one of a project folder, --impl and --submissions");
        if (project != null && !Files.isDirectory(project))
            throw new UsageException("'" + project + "' is not a folder: give a course project folder, or --impl PATH");
        if (impl != null && !Files.exists(impl))
            throw new UsageException("--impl " + impl + ": no such file or directory");
        if (submissions != null && !Files.isDirectory(submissions))
            throw new UsageException("--submissions " + submissions + ": not a folder (give a folder with a subfolder, "
                    + "jar or zip per submission)");
        RenderCommand.readable(model, "model");
        RenderCommand.readable(reference, "reference picture");
        final boolean jsonOut = json != null && json.toString().equals("-");
        if (!jsonOut)
            writable(json, "--json");
        writable(csv, "--csv");
        writable(html, "--html");
        folder(feedback, "--feedback");
        if (submissions != null)
            folder(gradescope, "--gradescope");
        else
            writable(gradescope, "--gradescope");
        final Map<String, Double> weights = points == null ? null : Points.read(points);
        final List<String> chosen = chosen();
        final boolean submitted = project != null || impl != null || submissions != null;
        if (submitted && !Confinement.available() && !unconfined)
            throw new UsageException("Java " + Runtime.version().feature() + " has no security manager to keep "
                    + "submitted code in its folder: run check with Java 17 to 23, or add --unconfined to run it with "
                    + "your rights (then use a container without network)");
        // The HTML report embeds the pictures; without --out they are kept only until it is written.
        final Path kept = pictures != null ? pictures : html != null ? Scratch.folder("raytracer-pictures") : null;
        try {
            return run(weights, chosen, submitted, jsonOut, kept);
        } finally {
            if (kept != null && pictures == null)
                Scratch.deleteQuietly(kept);
        }
    }

    private int run(final Map<String, Double> weights, final List<String> chosen, final boolean submitted,
            final boolean jsonOut, final Path kept) throws UsageException, IOException, InterruptedException {
        final Grading.Settings settings = new Grading.Settings(model, reference, timeout,
                totalTimeout == null ? Double.POSITIVE_INFINITY : totalTimeout, chosen, kept,
                Confinement.available() && !unconfined);
        // '-' puts the JSON on standard output alone.
        final PrintStream table = jsonOut ? new PrintStream(OutputStream.nullOutputStream()) : out;
        if (submitted && !settings.confined())
            table.println("warning: submitted code runs unconfined, with your rights (--unconfined" + (Confinement.available()
                    ? ")" : "; Java " + Runtime.version().feature() + " has no security manager)"));
        if (submissions != null)
            return batch(settings, weights, table, jsonOut);
        final Path given = project != null ? project : impl;
        table.println("check of " + (given == null ? "this project's own classes" : given) + " (time limit "
                + seconds(timeout) + " s per check" + (totalTimeout == null ? "" : ", " + seconds(totalTimeout)
                        + " s for all") + ")");
        final SubmissionReport report = given == null ? Grading.project(settings)
                : Grading.grade(given.toString(), given, settings);
        if (report.outcome() == SubmissionReport.Outcome.NOTHING_TO_GRADE
                || report.outcome() == SubmissionReport.Outcome.UNREADABLE)
            throw new UsageException((impl != null ? "--impl " : "") + given + ": "
                    + (report.outcome() == SubmissionReport.Outcome.NOTHING_TO_GRADE ? "nothing to grade: " : "")
                    + report.problem());
        if (!report.graded())
            throw new IOException(report.problem());
        table.print(facts(report));
        final List<Result> results = report.results();
        table.print(CheckReport.table(results, strict));
        table.println(CheckReport.summary(results) + (weights == null ? ""
                : String.format(Locale.ROOT, "; %s of %s points", CheckReport.number(report.earned(weights)),
                        CheckReport.number(results.stream().mapToDouble(r -> weights.getOrDefault(r.name(), 0.0)).sum())))
                + String.format(Locale.ROOT, " (%.1f s)", report.seconds()));
        table.println("pictures pass with at most " + String.format(Locale.ROOT, "%.1f %%", 100 * Checker.PIXEL_SHARE)
                + " of pixels off by more than " + Checker.PIXEL_LEVELS + " levels; times fail at more than "
                + String.format(Locale.ROOT, "%.0f", Checker.SLOWER) + " times the project's");
        table.print(CheckReport.cutShort(results));
        if (results.stream().anyMatch(r -> r.status() == Status.TIMEOUT && r.numbers().getOrDefault("mayOnlyBeSlow", 1.0) > 0))
            table.println("a check that times out while its code still moves may only be slow: give it more time with "
                    + "--timeout SECONDS (now " + seconds(timeout) + ")");
        if (pictures != null)
            table.println(picturesLine(report.pictures(), pictures));
        final CheckReport.Run run = new CheckReport.Run(given == null ? null : given.toString(), timeout, strict, weights,
                settings.confined());
        if (html != null)
            HtmlReport.write(html, "check of " + (given == null ? "this project" : given), List.of(report), run);
        if (feedback != null)
            Feedback.write(feedback, report, run);
        if (gradescope != null)
            Gradescope.write(gradescope, report, weights);
        final Map<String, Object> json = CheckReport.header();
        json.putAll(BatchReport.json(report, run));
        if (jsonOut)
            CheckReport.writeJson(out, json);
        else if (this.json != null)
            CheckReport.writeJson(this.json, json);
        if (csv != null)
            BatchReport.writeCsv(csv, List.of(report), weights, strict);
        return report.exitCode(strict);
    }

    /** What the report says before the table: what was left out, what is missing, compile errors, forged lines. */
    private static String facts(final SubmissionReport r) {
        final SubmissionReport.Facts f = r.facts();
        final StringBuilder b = new StringBuilder();
        if (f.model() != null)
            b.append("model: ").append(f.model()).append('\n');
        if (!f.frameworkCopies().isEmpty())
            b.append("its copies of ").append(f.frameworkCopies().size()).append(" framework classes are left out, "
                    + "the tool's are used: ").append(String.join(", ", f.frameworkCopies())).append('\n');
        if (!f.toolClashes().isEmpty())
            b.append("left out, as named like the tool's own classes: ").append(String.join(", ", f.toolClashes()))
                    .append('\n');
        if (!f.testsLeftOut().isEmpty())
            b.append("its tests are left out (they need JUnit): ").append(String.join(", ", f.testsLeftOut())).append('\n');
        if (!f.compileErrors().isEmpty()) {
            b.append(f.compileErrors().size()).append(f.compileErrors().size() == 1 ? " compile error" : " compile errors")
                    .append(" (what does not compile is left out, and the checks that need it fail):\n");
            for (final CompileError e : f.compileErrors())
                b.append(e.shown());
        }
        if (!f.missing().isEmpty())
            b.append("missing from the submission: ").append(String.join(", ", f.missing())).append('\n');
        if (!f.forged().isEmpty())
            b.append("the submission printed ").append(f.forged().size()).append(f.forged().size() == 1 ? " line" : " lines")
                    .append(" that imitate the check's own; ignored\n");
        return b.toString();
    }

    private static String picturesLine(final Checker.Pictures kept, final Path pictures) {
        if (kept.dir() == null)
            return "no pictures kept in " + pictures + ": the fidelity section did not run";
        return (kept.written().isEmpty() ? "no pictures kept in " + pictures
                : "pictures of the course scene in " + pictures + ": " + String.join(", ", kept.written()))
                + (kept.missing().isEmpty() ? "" : "; not there: " + kept.missing());
    }

    /**
     * Every entry of the submissions folder, in name order, a row each: graded, or named with why not.
     * What is written (CSV, JSON) is replaced after each submission, so an interrupted batch keeps every
     * submission already checked.
     */
    private int batch(final Grading.Settings settings, final Map<String, Double> weights, final PrintStream table,
            final boolean jsonOut) throws UsageException, IOException, InterruptedException {
        final List<Path> entries;
        try (Stream<Path> list = Files.list(submissions)) {
            entries = list.sorted().toList();
        }
        if (entries.isEmpty())
            throw new UsageException("--submissions " + submissions + ": the folder is empty");
        table.println("check of " + entries.size() + " entries in " + submissions + " (time limit " + seconds(timeout)
                + " s per check" + (totalTimeout == null ? "" : ", " + seconds(totalTimeout) + " s per submission") + ")");
        final List<SubmissionReport> rows = new ArrayList<>();
        final CheckReport.Run run = new CheckReport.Run(null, timeout, strict, weights, settings.confined());
        int worst = 0;
        for (int i = 0; i < entries.size(); i++) {
            final Path entry = entries.get(i);
            final String name = entry.getFileName().toString();
            final SubmissionReport row;
            if (name.startsWith("."))
                row = SubmissionReport.notGraded(name, SubmissionReport.Outcome.SKIPPED, "hidden");
            else if (!Files.isDirectory(entry) && !Submission.isArchiveName(entry))
                row = SubmissionReport.notGraded(name, SubmissionReport.Outcome.SKIPPED, "not a folder, jar or zip");
            else
                row = Grading.grade(name, entry, settings.picturesIn(settings.pictures() == null ? null
                        : settings.pictures().resolve(Feedback.safeName(name))));
            rows.add(row);
            worst = Math.max(worst, row.exitCode(strict));
            table.printf(Locale.ROOT, "[%d/%d] %s: %s%n", i + 1, entries.size(), name, line(row));
            write(rows, run, weights, jsonOut);
            if (feedback != null)
                Feedback.write(feedback, row, run);
            if (gradescope != null)
                Gradescope.write(gradescope.resolve(Feedback.safeName(name) + ".json"), row, weights);
        }
        table.print(BatchReport.table(rows, weights, strict));
        if (jsonOut)
            CheckReport.writeJson(out, batchJson(rows, run));
        return worst;
    }

    private static String line(final SubmissionReport r) {
        if (!r.graded())
            return r.outcome().word() + ": " + r.problem();
        final String notes = BatchReport.notes(r);
        return CheckReport.summary(r.results()).substring("check: ".length())
                + String.format(Locale.ROOT, " (%.1f s)", r.seconds()) + (notes.isEmpty() ? "" : "; " + notes);
    }

    /** The batch's files as they stand, each replaced whole. */
    private void write(final List<SubmissionReport> rows, final CheckReport.Run run, final Map<String, Double> weights,
            final boolean jsonOut) throws IOException {
        if (json != null && !jsonOut)
            CheckReport.writeJson(json, batchJson(rows, run));
        if (csv != null)
            BatchReport.writeCsv(csv, rows, weights, strict);
        if (html != null)
            HtmlReport.write(html, "check of " + rows.size() + " submissions in " + submissions, rows, run);
    }

    private static Map<String, Object> batchJson(final List<SubmissionReport> rows, final CheckReport.Run run) {
        final Map<String, Object> all = CheckReport.header();
        final List<Map<String, Object>> list = new ArrayList<>();
        for (final SubmissionReport r : rows)
            list.add(BatchReport.json(r, run));
        all.put("submissions", list);
        return all;
    }

    /** The names of the checks of the chosen sections, in the catalog's order. */
    private List<String> chosen() throws UsageException {
        final List<String> known = Catalog.SECTIONS;
        if (sections != null)
            // Split here, keeping empty names, so that "api," is an error, not "api".
            sections = sections.stream().flatMap(s -> Arrays.stream(s.split(",", -1)))
                    .map(s -> s.strip().toLowerCase(Locale.ROOT)).toList();
        if (sections != null)
            for (final String s : sections)
                if (s.isEmpty())
                    throw new UsageException("--sections: an empty name; give names separated by single commas");
                else if (!known.contains(s))
                    throw new UsageException("--sections: '" + s + "' is not a section; the sections are "
                            + String.join(", ", known));
        return Catalog.all().stream().filter(c -> sections == null || sections.contains(c.section()))
                .map(Check::name).toList();
    }

    /** Said before the run: a folder of files to write must be one, or be made in a folder that is there. */
    private static void folder(final Path dir, final String option) throws UsageException, IOException {
        if (dir == null)
            return;
        if (Files.exists(dir) && !Files.isDirectory(dir))
            throw new UsageException(option + " " + dir + ": is a file, not a folder");
        final Path parent = dir.toAbsolutePath().getParent();
        if (!Files.exists(dir) && (parent == null || !Files.isDirectory(parent)))
            throw new UsageException(option + " " + dir + ": the folder " + parent + " does not exist");
        Files.createDirectories(dir);
    }

    /** Said before the run, not after it: the file must have a directory to go into. */
    private static void writable(final Path file, final String option) throws UsageException {
        if (file == null)
            return;
        final Path dir = file.toAbsolutePath().getParent();
        if (Files.isDirectory(file))
            throw new UsageException(option + " " + file + ": is a directory, not a file");
        if (dir == null || !Files.isDirectory(dir))
            throw new UsageException(option + " " + file + ": the directory " + dir + " does not exist");
    }

    /** 10 for 10.0, 2.5 for 2.5. */
    private static String seconds(final double s) {
        return s == Math.rint(s) && Math.abs(s) < 1e15 ? Long.toString((long) s) : Double.toString(s);
    }
}
