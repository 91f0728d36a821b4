package raytracer.check;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import java.util.zip.ZipFile;

import javax.tools.Diagnostic;
import javax.tools.DiagnosticCollector;
import javax.tools.JavaCompiler;
import javax.tools.JavaFileObject;
import javax.tools.StandardJavaFileManager;
import javax.tools.ToolProvider;

import raytracer.check.course.ApiSignatures;

/**
 * What a user hands {@code check}: compiled classes (a directory or jar), or sources (an impl
 * folder, or a whole course project with its impl folder, src/impl/java, or everything under src/ as
 * later editions and Eclipse keep it). Sources are compiled here against the project's framework:
 * copies of the framework's own classes in a project are left out (the project's are used), and
 * the files left out are named. A project's obj/bunny.obj becomes the course scene's model.
 */
public final class Submission implements AutoCloseable {

    /** The course's impl classes: a student writes these; every other class of the API is the framework's. */
    private static final Set<String> IMPL = Set.of("raytracer.geom.GeomFactory", "raytracer.geom.Plane",
            "raytracer.geom.Sphere", "raytracer.shade.ShaderFactory", "raytracer.shade.CheckerBoard",
            "raytracer.shade.Phong", "raytracer.core.OBJReader", "raytracer.core.def.BVH");

    private final Path classes;
    private final Path compiledInto;
    private final Path model;
    private final List<String> frameworkCopies, replacedFramework;

    private Submission(final Path classes, final Path compiledInto, final Path model, final List<String> frameworkCopies,
            final List<String> replacedFramework) {
        this.classes = classes;
        this.compiledInto = compiledInto;
        this.model = model;
        this.frameworkCopies = frameworkCopies;
        this.replacedFramework = replacedFramework;
    }

    /** A submission whose classes the user compiled. */
    public static Submission compiled(final Path classes) throws IOException {
        return new Submission(classes, null, null, List.of(), frameworkIn(classes));
    }

    /** The simple names of the framework's classes a directory or jar of classes holds. */
    private static List<String> frameworkIn(final Path classes) throws IOException {
        final Set<String> framework = frameworkClasses();
        final List<String> found = new ArrayList<>();
        final List<String> entries = new ArrayList<>();
        if (Files.isDirectory(classes)) {
            try (Stream<Path> files = Files.walk(classes)) {
                files.forEach(f -> entries.add(classes.relativize(f).toString().replace('\\', '/')));
            }
        } else {
            try (ZipFile jar = new ZipFile(classes.toFile())) {
                jar.stream().forEach(e -> entries.add(e.getName()));
            }
        }
        for (final String e : entries)
            if (e.endsWith(".class") && framework.contains(e.substring(0, e.length() - 6).replace('/', '.')))
                found.add(e.substring(e.lastIndexOf('/') + 1, e.length() - 6));
        found.sort(null);
        return found;
    }

    /** Whether the path holds Java sources of the course's packages rather than classes. */
    public static boolean isSources(final Path path) throws IOException {
        if (!Files.isDirectory(path))
            return false;
        try (Stream<Path> files = Files.walk(path)) {
            return files.anyMatch(f -> f.toString().endsWith(".java"));
        }
    }

    /**
     * Finds the impl sources in the folder (a project or an impl folder), compiles them into a
     * temporary directory that {@link #close()} deletes, and takes the project's obj/bunny.obj.
     *
     * @throws CompileException naming each error as file:line, or saying that no impl source was found
     */
    public static Submission sources(final Path folder) throws IOException, CompileException {
        final Path root = sourceRoot(folder);
        final List<Path> sources = new ArrayList<>();
        final List<String> copies = new ArrayList<>();
        final Set<String> framework = frameworkClasses();
        try (Stream<Path> files = Files.walk(root)) {
            for (final Path f : files.filter(p -> p.toString().endsWith(".java")).sorted().toList()) {
                final String name = root.relativize(f).toString().replace('\\', '/').replaceAll("\\.java$", "")
                        .replace('/', '.');
                // A student's own JUnit tests under src/ need JUnit, which the check has not.
                if (!name.startsWith("raytracer.") || Files.readString(f).contains("import org.junit")
                        || Files.readString(f).contains("import static org.junit"))
                    continue;
                if (framework.contains(name))
                    copies.add(name.substring(name.lastIndexOf('.') + 1));
                else
                    sources.add(f);
            }
        }
        if (sources.stream().noneMatch(f -> IMPL.contains(className(root, f))))
            throw CompileException.notFound(folder + ": no impl classes (raytracer/geom/Plane.java, ...) under " + root);
        final Path into = Files.createTempDirectory("raytracer-impl-");
        try {
            compile(sources, into);
        } catch (final CompileException | IOException | RuntimeException e) {
            delete(into);
            throw e;
        }
        final Path bunny = folder.resolve("obj").resolve("bunny.obj").normalize();
        return new Submission(into, into, Files.isRegularFile(bunny) ? bunny : null, copies, List.of());
    }

    /** The folder whose raytracer/ tree holds the impl sources: impl/, src/impl/java, src/, or the folder itself. */
    private static Path sourceRoot(final Path folder) throws CompileException {
        for (final String candidate : List.of("impl", "src/impl/java", "src/main/java", "src", "."))
            if (Files.isDirectory(folder.resolve(candidate).resolve("raytracer")))
                return folder.resolve(candidate).normalize();
        throw CompileException.notFound(folder + ": no raytracer/ source folder in it, nor in its impl/, src/impl/java or src/");
    }

    private static String className(final Path root, final Path file) {
        return root.relativize(file).toString().replace('\\', '/').replaceAll("\\.java$", "").replace('/', '.');
    }

    /** The framework's classes: the API's top-level classes that are not the impl folder's. */
    private static Set<String> frameworkClasses() {
        final Set<String> names = new TreeSet<>();
        for (final ApiSignatures.Declared d : ApiSignatures.bundled())
            if (!d.className().contains("$") && !IMPL.contains(d.className()))
                names.add(d.className());
        return names;
    }

    private static void compile(final List<Path> sources, final Path into) throws IOException, CompileException {
        final JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        if (javac == null)
            throw new CompileException("this Java runtime has no compiler: run check with a JDK, or give compiled classes");
        final DiagnosticCollector<JavaFileObject> diagnostics = new DiagnosticCollector<>();
        try (StandardJavaFileManager files = javac.getStandardFileManager(diagnostics, Locale.ROOT, null)) {
            final List<String> options = List.of("-d", into.toString(), "-cp", System.getProperty("java.class.path"),
                    "-proc:none", "-nowarn", "-encoding", "UTF-8", "-Xlint:none");
            final boolean ok = javac.getTask(new StringWriter(), files, diagnostics, options, null,
                    files.getJavaFileObjectsFromPaths(sources)).call();
            if (!ok)
                throw new CompileException(diagnostics.getDiagnostics().stream()
                        .filter(d -> d.getKind() == Diagnostic.Kind.ERROR).map(Submission::line)
                        .collect(Collectors.joining("\n")));
        }
    }

    /**
     * "impl/raytracer/geom/Plane.java:12: cannot find symbol; symbol: variable EPSX; location: class
     * Constants": javac's message on one line.
     */
    private static String line(final Diagnostic<? extends JavaFileObject> d) {
        final String file = d.getSource() == null ? "" : Path.of(d.getSource().toUri()).toString() + ":" + d.getLineNumber() + ": ";
        return file + d.getMessage(Locale.ROOT).lines().map(l -> l.strip().replaceAll("\\s+", " "))
                .filter(l -> !l.isEmpty()).collect(Collectors.joining("; "));
    }

    /** The directory or jar of the classes, for the check JVM's class path. */
    public Path classes() {
        return classes;
    }

    /** The project's own model of the course scene (its obj/bunny.obj), or null. */
    public Path model() {
        return model;
    }

    /**
     * The simple names of the framework's classes among compiled classes: they replace the project's, so
     * the checks grade them too (their Triangle, say).
     */
    public List<String> replacedFramework() {
        return replacedFramework;
    }

    /** The simple names of the framework's classes the sources held copies of, which were left out. */
    public List<String> frameworkCopies() {
        return frameworkCopies;
    }

    @Override
    public void close() throws IOException {
        if (compiledInto != null)
            delete(compiledInto);
    }

    private static void delete(final Path dir) throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            for (final Path p : files.sorted(Comparator.reverseOrder()).toList())
                Files.deleteIfExists(p);
        }
    }

    /** Sources that could not be compiled, or not found; the message names each error as file:line. */
    public static final class CompileException extends Exception {
        private static final long serialVersionUID = 1L;
        private final boolean found;

        public CompileException(final String message) {
            this(message, true);
        }

        private CompileException(final String message, final boolean found) {
            super(message);
            this.found = found;
        }

        static CompileException notFound(final String message) {
            return new CompileException(message, false);
        }

        /** Whether there were sources, which did not compile; false where none were found. */
        public boolean found() {
            return found;
        }
    }
}
