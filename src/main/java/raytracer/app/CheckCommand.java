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
import java.util.zip.ZipException;
import java.util.zip.ZipFile;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import raytracer.check.BatchReport;
import raytracer.check.Checker;
import raytracer.check.CheckReport;
import raytracer.check.Points;
import raytracer.check.Result;
import raytracer.check.Submission;
import raytracer.check.course.Catalog;
import raytracer.check.course.Check;
import raytracer.check.course.Status;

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
        if (impl != null && !Submission.isSources(impl))
            implementation(impl);
        if (submissions != null && !Files.isDirectory(submissions))
            throw new UsageException("--submissions " + submissions + ": not a folder (give a folder with a subfolder "
                    + "or jar per submission)");
        RenderCommand.readable(model, "model");
        RenderCommand.readable(reference, "reference picture");
        final boolean jsonOut = json != null && json.toString().equals("-");
        if (!jsonOut)
            writable(json, "--json");
        writable(csv, "--csv");
        final Map<String, Double> weights = points == null ? null : Points.read(points);
        final List<String> chosen = chosen();
        // '-' puts the JSON on standard output alone.
        final PrintStream table = jsonOut ? new PrintStream(OutputStream.nullOutputStream()) : out;
        if (submissions != null)
            return batch(chosen, weights, table, jsonOut);
        final Path given = project != null ? project : impl;
        try (Submission submission = given == null ? null
                : project != null || Submission.isSources(given) ? Submission.sources(given) : Submission.compiled(given)) {
            table.println("check of " + (given == null ? "this project's own classes" : given) + " (time limit "
                    + seconds(timeout) + " s per check" + (totalTimeout == null ? "" : ", " + seconds(totalTimeout)
                            + " s for all") + ")");
            final long t0 = System.nanoTime();
            final List<Result> results = run(submission, chosen, pictures, table);
            table.print(CheckReport.table(results, strict));
            table.println(CheckReport.summary(results) + (weights == null ? ""
                    : String.format(Locale.ROOT, "; %s of %s points", CheckReport.number(CheckReport.earned(weights, results)),
                            CheckReport.number(results.stream().mapToDouble(r -> weights.getOrDefault(r.name(), 0.0)).sum())))
                    + String.format(Locale.ROOT, " (%.1f s)", (System.nanoTime() - t0) / 1e9));
            table.println("pictures pass with at most " + String.format(Locale.ROOT, "%.1f %%", 100 * Checker.PIXEL_SHARE)
                    + " of pixels off by more than " + Checker.PIXEL_LEVELS + " levels; times fail at more than "
                    + String.format(Locale.ROOT, "%.0f", Checker.SLOWER) + " times the project's");
            table.print(CheckReport.cutShort(results));
            if (results.stream().anyMatch(r -> r.status() == Status.TIMEOUT))
                table.println("a check that times out may only be slow: give it more time with --timeout SECONDS (now "
                        + seconds(timeout) + ")");
            // The pictures are kept where the picture was compared, passed or not.
            if (pictures != null) {
                final Result picture = results.stream().filter(r -> r.name().equals(Catalog.PICTURE)).findFirst()
                        .orElse(null);
                if (picture != null && (picture.status() == Status.PASS || picture.status() == Status.FAIL))
                    table.println("pictures of the course scene in " + pictures + ": " + Checker.YOURS + ", "
                            + Checker.EXPECTED + ", " + Checker.DIFFERENCE);
                else
                    table.println("no pictures kept in " + pictures + ": " + (picture == null
                            ? "the fidelity section did not run"
                            : "the course scene was not rendered (" + CheckReport.word(picture.status()) + ")"));
            }
            final Map<String, Object> report = CheckReport.header();
            report.putAll(CheckReport.json(new CheckReport.Run(given == null ? null : given.toString(), timeout, strict, weights),
                    results));
            if (jsonOut)
                CheckReport.writeJson(out, report);
            else if (json != null)
                CheckReport.writeJson(json, report);
            if (csv != null)
                BatchReport.writeCsv(csv, List.of(new BatchReport.Row(given == null ? "this project" : given.toString(),
                        results, null)), weights);
            return CheckReport.exitCode(results, strict);
        } catch (final Submission.CompileException e) {
            throw new UsageException(e.found() ? "cannot compile " + given + ":\n" + e.getMessage() : e.getMessage());
        }
    }

    /** The checks of one submission (null: the project itself), with what the table says of it first. */
    private List<Result> run(final Submission submission, final List<String> chosen, final Path keepPictures,
            final PrintStream table) throws IOException, InterruptedException {
        final Path modelUsed = model != null ? model : submission == null ? null : submission.model();
        if (submission != null && !submission.frameworkCopies().isEmpty())
            table.println("its copies of " + submission.frameworkCopies().size() + " framework classes are left "
                    + "out, this project's are used: " + String.join(", ", submission.frameworkCopies()));
        if (submission != null && !submission.replacedFramework().isEmpty())
            table.println("its own framework classes replace this project's: "
                    + String.join(", ", submission.replacedFramework()));
        if (modelUsed != null && model == null)
            table.println("model: " + modelUsed);
        return Checker.run(new Checker.Options(submission == null ? null : submission.classes(), modelUsed, reference,
                timeout, totalTimeout == null ? Double.POSITIVE_INFINITY : totalTimeout, keepPictures), chosen);
    }

    /** Every subfolder or jar of the submissions folder, checked in name order: a line each, then a table. */
    private int batch(final List<String> chosen, final Map<String, Double> weights, final PrintStream table,
            final boolean jsonOut) throws UsageException, IOException, InterruptedException {
        final List<Path> entries;
        try (Stream<Path> list = Files.list(submissions)) {
            entries = list.filter(p -> Files.isDirectory(p) || p.toString().endsWith(".jar")).sorted().toList();
        }
        if (entries.isEmpty())
            throw new UsageException("--submissions " + submissions + ": no subfolder or jar in it");
        table.println("check of " + entries.size() + " submissions in " + submissions + " (time limit " + seconds(timeout)
                + " s per check" + (totalTimeout == null ? "" : ", " + seconds(totalTimeout) + " s per submission") + ")");
        final List<BatchReport.Row> rows = new ArrayList<>();
        int worst = 0;
        for (int i = 0; i < entries.size(); i++) {
            final Path entry = entries.get(i);
            final String name = entry.getFileName().toString();
            final long t0 = System.nanoTime();
            BatchReport.Row row;
            try (Submission submission = Submission.isSources(entry) ? Submission.sources(entry)
                    : Submission.compiled(entry)) {
                final List<Result> results = run(submission, chosen,
                        pictures == null ? null : pictures.resolve(name), new PrintStream(OutputStream.nullOutputStream()));
                row = new BatchReport.Row(name, results, null);
                worst = Math.max(worst, CheckReport.exitCode(results, strict));
                table.printf(Locale.ROOT, "[%d/%d] %s: %s (%.1f s)%n", i + 1, entries.size(), name,
                        CheckReport.summary(results).substring("check: ".length()), (System.nanoTime() - t0) / 1e9);
            } catch (final Submission.CompileException e) {
                row = new BatchReport.Row(name, List.of(), e.getMessage());
                worst = Math.max(worst, RenderCommand.FAILED);
                table.printf(Locale.ROOT, "[%d/%d] %s: does not compile: %s%n", i + 1, entries.size(), name,
                        e.getMessage().lines().findFirst().orElse(""));
            }
            rows.add(row);
        }
        table.print(BatchReport.table(rows, weights));
        if (json != null) {
            final Map<String, Object> all = CheckReport.header();
            all.put("submissions", BatchReport.json(rows, new CheckReport.Run(null, timeout, strict, weights)));
            if (jsonOut)
                CheckReport.writeJson(out, all);
            else
                CheckReport.writeJson(json, all);
        }
        if (csv != null)
            BatchReport.writeCsv(csv, rows, weights);
        return worst;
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

    /** The implementation must be a class directory or a jar with classes of the course's packages. */
    private static void implementation(final Path path) throws UsageException {
        if (!Files.exists(path))
            throw new UsageException("--impl " + path + ": no such file or directory");
        if (Files.isDirectory(path)) {
            try (Stream<Path> files = Files.walk(path)) {
                if (files.noneMatch(f -> f.toString().endsWith(".class")
                        && path.relativize(f).toString().startsWith("raytracer")))
                    throw new UsageException("--impl " + path + ": a directory without compiled classes of the course "
                            + "(raytracer/.../*.class); give the class folder, not the sources");
            } catch (final IOException e) {
                throw new UsageException("--impl " + path + ": cannot read the directory: " + e.getMessage());
            }
            return;
        }
        try (ZipFile jar = new ZipFile(path.toFile())) {
            if (jar.stream().noneMatch(e -> e.getName().startsWith("raytracer/") && e.getName().endsWith(".class")))
                throw new UsageException("--impl " + path + ": a jar without classes of the course (raytracer/.../*.class)");
        } catch (final ZipException e) {
            throw new UsageException("--impl " + path + ": neither a directory of classes nor a jar");
        } catch (final IOException e) {
            throw new UsageException("--impl " + path + ": cannot read it: " + e.getMessage());
        }
    }
}
