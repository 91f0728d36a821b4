package raytracer.app;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.stream.Stream;
import java.util.zip.ZipException;
import java.util.zip.ZipFile;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import raytracer.check.Checker;
import raytracer.check.Report;
import raytracer.check.Result;
import raytracer.check.course.Catalog;
import raytracer.check.course.Check;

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

    @Option(names = "--impl", paramLabel = "PATH", description = "a directory of compiled classes or a jar with "
            + "(some of) the course's classes; they take precedence over this project's (default: this project)")
    Path impl;
    @Option(names = "--model", paramLabel = "FILE", description = "OBJ model of the course scene for the fidelity "
            + "check (default: the bundled scenes/pebble.obj); give --reference with it")
    Path model;
    @Option(names = "--reference", paramLabel = "PNG", description = "the picture the course scene must match "
            + "(default: the bundled reference/course-pebble-640x480.png)")
    Path reference;
    @Option(names = "--json", paramLabel = "FILE", description = "also write the results as JSON")
    Path json;
    @Option(names = "--strict", description = "let the checks beyond the course (robustness, speed, and behaviour "
            + "the course's text does not ask for) count in the exit code too")
    boolean strict;
    @Option(names = "--sections", paramLabel = "NAMES", split = ",", description = "only these sections, comma "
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
        if (impl != null)
            implementation(impl);
        RenderCommand.readable(model, "model");
        RenderCommand.readable(reference, "reference picture");
        writable(json);
        final long t0 = System.nanoTime();
        final List<Result> results = Checker.run(new Checker.Options(impl, model, reference, timeout), chosen());
        out.println("check of " + (impl == null ? "this project's own classes" : impl) + " (time limit "
                + seconds(timeout) + " s per check)");
        out.print(Report.table(results));
        out.println(Report.summary(results) + String.format(Locale.ROOT, " (%.1f s)", (System.nanoTime() - t0) / 1e9));
        out.println("pictures pass with at most " + String.format(Locale.ROOT, "%.1f %%", 100 * Checker.PIXEL_SHARE)
                + " of pixels off by more than " + Checker.PIXEL_LEVELS + " levels; times fail at more than "
                + String.format(Locale.ROOT, "%.0f", Checker.SLOWER) + " times the project's");
        if (json != null)
            Report.writeJson(json, impl == null ? null : impl.toString(), timeout, strict, results);
        return Report.exitCode(results, strict);
    }

    /** The names of the checks of the chosen sections, in the catalog's order. */
    private List<String> chosen() throws UsageException {
        final List<String> known = Catalog.SECTIONS;
        if (sections != null)
            for (final String s : sections)
                if (!known.contains(s))
                    throw new UsageException("--sections: '" + s + "' is not a section; the sections are "
                            + String.join(", ", known));
        return Catalog.all().stream().filter(c -> sections == null || sections.contains(c.section()))
                .map(Check::name).toList();
    }

    /** Said before the run, not after it: the JSON file must have a directory to go into. */
    private static void writable(final Path file) throws UsageException {
        if (file == null)
            return;
        final Path dir = file.toAbsolutePath().getParent();
        if (Files.isDirectory(file))
            throw new UsageException("--json " + file + ": is a directory, not a file");
        if (dir == null || !Files.isDirectory(dir))
            throw new UsageException("--json " + file + ": the directory " + dir + " does not exist");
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
