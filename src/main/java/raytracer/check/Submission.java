package raytracer.check;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;
import java.util.zip.ZipException;
import java.util.zip.ZipFile;

import raytracer.sandbox.ClassRole;
import raytracer.sandbox.ClassSource;
import raytracer.sandbox.CourseLayout;
import raytracer.sandbox.Scratch;

/**
 * What someone hands {@code check} or {@code render --impl}: a folder of sources (an impl folder, or a
 * course project with impl/, src/impl/java or src/) or of compiled classes (an Eclipse bin/, a
 * target/classes), a jar of classes or of sources, or a zip of any of these (unpacked safely). Sources
 * are compiled against the course's framework as the tool has it; what does not compile is left out
 * and its errors kept. Only the submission is graded: its copies of framework classes, and classes
 * named like the tool's, are left out (and named), and an impl class it lacks stays missing. A
 * project's obj/bunny.obj becomes the course scene's model.
 */
public final class Submission implements AutoCloseable {

    /** Folders searched for sources or classes below a submission, in this order of preference at equal depth. */
    private static final List<String> SOURCE_FOLDERS = List.of("impl", "src/impl/java", "src/main/java", "src");
    private static final int SEARCH_DEPTH = 5;

    private final Path classes;
    private final Path model;
    private final List<String> implClasses, missing, frameworkCopies, toolClashes, testsLeftOut;
    private final Map<String, String> notCompiled;
    private final List<CompileError> compileErrors;
    private final List<Path> temporary;

    private Submission(final Path classes, final Path model, final List<String> implClasses, final List<String> missing,
            final List<String> frameworkCopies, final List<String> toolClashes, final List<String> testsLeftOut,
            final Map<String, String> notCompiled, final List<CompileError> compileErrors, final List<Path> temporary) {
        this.classes = classes;
        this.model = model;
        this.implClasses = List.copyOf(implClasses);
        this.missing = List.copyOf(missing);
        this.frameworkCopies = List.copyOf(frameworkCopies);
        this.toolClashes = List.copyOf(toolClashes);
        this.testsLeftOut = List.copyOf(testsLeftOut);
        this.notCompiled = Map.copyOf(notCompiled);
        this.compileErrors = List.copyOf(compileErrors);
        this.temporary = List.copyOf(temporary);
    }

    /**
     * Why a submission cannot be graded: nothing of the course's in it, or a file that cannot be read; the
     * message does not name the submission, which the caller does.
     */
    public static final class NotGradable extends Exception {
        private static final long serialVersionUID = 1L;
        private final boolean unreadable;

        NotGradable(final String message, final boolean unreadable) {
            super(message);
            this.unreadable = unreadable;
        }

        /** Whether the file could not be read at all (a broken jar), rather than holding nothing to grade. */
        public boolean unreadable() {
            return unreadable;
        }
    }

    /**
     * Opens what was handed in: finds its sources or classes, compiles sources, names what is left out.
     *
     * @throws NotGradable naming what was looked for when there is nothing of the course's to grade, or
     *                     naming the problem when the file cannot be read
     */
    public static Submission open(final Path entry) throws NotGradable, IOException {
        if (Files.isDirectory(entry))
            return folder(entry, entry, new ArrayList<>());
        if (!Files.isRegularFile(entry))
            throw new NotGradable("no such file or folder", true);
        final String name = entry.getFileName().toString().toLowerCase(Locale.ROOT);
        if (!name.endsWith(".jar") && !name.endsWith(".zip"))
            throw new NotGradable("not a folder, jar or zip", true);
        return archive(entry);
    }

    /** Whether a file name is one {@link #open} takes besides a folder. */
    public static boolean isArchiveName(final Path file) {
        final String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".jar") || name.endsWith(".zip");
    }

    private static Submission archive(final Path file) throws NotGradable, IOException {
        final boolean classesAtRoot;
        try (ZipFile zip = new ZipFile(file.toFile())) {
            classesAtRoot = zip.stream().anyMatch(e -> e.getName().startsWith("raytracer/") && isImplFile(e.getName(), ".class"))
                    && zip.stream().noneMatch(e -> isImplFile(e.getName(), ".java"));
        } catch (final ZipException e) {
            throw new NotGradable("not a readable jar or zip (" + e.getMessage() + ")", true);
        }
        if (classesAtRoot)
            return classes(file, file, null, new ArrayList<>());
        final Path unpacked = Scratch.folder("raytracer-submission");
        final List<Path> temporary = new ArrayList<>(List.of(unpacked));
        try {
            try {
                SafeUnzip.unpack(file, unpacked);
            } catch (final SafeUnzip.Refused e) {
                throw new NotGradable("not unpacked: " + e.getMessage(), true);
            } catch (final ZipException e) {
                throw new NotGradable("not a readable jar or zip (" + e.getMessage() + ")", true);
            }
            return folder(unpacked, file, temporary);
        } catch (final NotGradable | IOException | RuntimeException e) {
            Scratch.deleteQuietly(unpacked);
            throw e;
        }
    }

    /** Whether the path ("bin/raytracer/geom/Plane.class") is an impl class's file of that kind. */
    private static boolean isImplFile(final String path, final String suffix) {
        final int at = path.indexOf("raytracer/");
        return path.endsWith(suffix) && at >= 0
                && CourseLayout.isImpl(path.substring(at, path.length() - suffix.length()).replace('/', '.'));
    }

    /** A folder: sources if it has impl sources, else classes if it has impl classes. */
    private static Submission folder(final Path folder, final Path shownAs, final List<Path> temporary)
            throws NotGradable, IOException {
        final Optional<Path> sources = best(folder, ".java");
        if (sources.isPresent())
            return compiled(folder, sources.get(), temporary);
        final Optional<Path> classRoot = best(folder, ".class");
        if (classRoot.isPresent())
            return classes(classRoot.get(), shownAs, modelNear(folder, classRoot.get()), temporary);
        throw new NotGradable("no impl sources or classes of the course ("
                + String.join(", ", implFiles()) + ") in it, nor under its " + String.join(", ", SOURCE_FOLDERS)
                + ", bin or other folders", false);
    }

    private static List<String> implFiles() {
        return CourseLayout.IMPL.stream().map(n -> CourseLayout.simpleName(n) + ".java").toList();
    }

    /**
     * The folder below which raytracer/ holds the most impl classes' files of that kind (.java or
     * .class); at equal counts the shallowest, then the course's own folders first.
     */
    private static Optional<Path> best(final Path folder, final String suffix) throws IOException {
        final Map<Path, Integer> counts = new LinkedHashMap<>();
        try (Stream<Path> walk = Files.walk(folder, SEARCH_DEPTH + 4)) {
            walk.filter(f -> f.toString().endsWith(suffix) && Files.isRegularFile(f)).forEach(f -> {
                final Path rel = folder.relativize(f);
                for (int i = 0; i < rel.getNameCount(); i++)
                    if (rel.getName(i).toString().equals("raytracer") && i <= SEARCH_DEPTH) {
                        final Path root = i == 0 ? folder : folder.resolve(rel.subpath(0, i));
                        final String name = rel.subpath(i, rel.getNameCount()).toString().replace('\\', '/');
                        final boolean impl = CourseLayout.isImpl(name.substring(0, name.length() - suffix.length())
                                .replace('/', '.'));
                        counts.merge(root, impl ? 1 : 0, Integer::sum);
                        break;
                    }
            });
        }
        return counts.entrySet().stream().filter(e -> e.getValue() > 0).sorted(Comparator
                .comparing((Map.Entry<Path, Integer> e) -> -e.getValue())
                .thenComparing(e -> folder.relativize(e.getKey()).getNameCount())
                .thenComparing(e -> preference(folder.relativize(e.getKey()).toString().replace('\\', '/'))))
                .map(Map.Entry::getKey).findFirst();
    }

    private static int preference(final String relative) {
        final int i = SOURCE_FOLDERS.indexOf(relative);
        return i < 0 ? SOURCE_FOLDERS.size() : i;
    }

    private static Submission classes(final Path root, final Path shownAs, final Path model, final List<Path> temporary)
            throws NotGradable, IOException {
        final List<String> impl = new ArrayList<>(), copies = new ArrayList<>(), clashes = new ArrayList<>();
        try (ClassSource source = ClassSource.open(root)) {
            for (final String c : source.classNames()) {
                final String top = CourseLayout.topLevel(c);
                switch (ClassRole.of(c, n -> ClassRole.toolHas(Submission.class.getClassLoader(), n))) {
                    case IMPL -> add(impl, CourseLayout.simpleName(top));
                    case FRAMEWORK_COPY -> add(copies, CourseLayout.simpleName(top));
                    case TOOL_CLASH -> add(clashes, top);
                    case OWN -> {
                        // A helper of the submission's: loaded when its code asks for it.
                    }
                }
            }
        } catch (final ZipException e) {
            throw new NotGradable("not a readable jar (" + e.getMessage() + ")", true);
        }
        if (impl.isEmpty())
            throw new NotGradable("no compiled impl classes of the course ("
                    + String.join(", ", implFiles()).replace(".java", ".class") + ") in it", false);
        return new Submission(root, model, inCourseOrder(impl),
                absent(impl, List.of()).stream().filter(Submission::namedByTheCourse).toList(), sorted(copies), sorted(clashes), List.of(), Map.of(), List.of(),
                temporary);
    }

    /** Compiles the sources below root into a temporary folder. */
    private static Submission compiled(final Path folder, final Path root, final List<Path> temporary)
            throws IOException {
        final List<Path> sources = new ArrayList<>();
        final List<String> copies = new ArrayList<>(), clashes = new ArrayList<>(), tests = new ArrayList<>(),
                impl = new ArrayList<>();
        final Map<Path, String> classOf = new LinkedHashMap<>();
        try (Stream<Path> files = Files.walk(root)) {
            for (final Path f : files.filter(p -> p.toString().endsWith(".java") && Files.isRegularFile(p)).sorted().toList()) {
                final String name = root.relativize(f).toString().replace('\\', '/').replaceAll("\\.java$", "")
                        .replace('/', '.');
                final String text = Files.readString(f);
                // A student's own JUnit tests need JUnit, which the check has not.
                if (text.contains("import org.junit") || text.contains("import static org.junit")) {
                    tests.add(name);
                    continue;
                }
                switch (ClassRole.of(name, n -> ClassRole.toolHas(Submission.class.getClassLoader(), n))) {
                    case FRAMEWORK_COPY -> add(copies, CourseLayout.simpleName(name));
                    case TOOL_CLASH -> add(clashes, name);
                    case IMPL, OWN -> {
                        sources.add(f);
                        classOf.put(f.toAbsolutePath().normalize(), name);
                    }
                }
            }
        }
        final Path into = Scratch.folder("raytracer-impl");
        temporary.add(into);
        final SourceCompiler.Outcome outcome;
        try {
            outcome = SourceCompiler.compile(sources, folder, into);
        } catch (final IOException | RuntimeException e) {
            temporary.forEach(Scratch::deleteQuietly);
            throw e;
        }
        final Map<Path, String> failedClasses = new LinkedHashMap<>();
        for (final Path f : outcome.failed())
            if (classOf.containsKey(f))
                failedClasses.put(f, classOf.get(f));
        for (final Path f : sources) {
            final String name = classOf.get(f.toAbsolutePath().normalize());
            if (CourseLayout.isImpl(name) && !failedClasses.containsValue(name))
                add(impl, CourseLayout.simpleName(name));
        }
        final List<String> absent = absent(impl, failedClasses.values());
        // Each class that did not compile, by its simple name, with its own first error.
        final Map<String, CompileError> firstErrors = new LinkedHashMap<>();
        failedClasses.forEach((f, name) -> firstErrors.put(CourseLayout.simpleName(name), outcome.errors().stream()
                .filter(e -> e.file().isEmpty() || f.endsWith(Path.of(e.file()).normalize())).findFirst().orElse(null)));
        final Map<String, String> notCompiled = new LinkedHashMap<>();
        for (final String name : failedClasses.values())
            notCompiled.put(name, notCompiledSentence(name, absent, firstErrors));
        // A class the course names is missing; a shape or shader of its own naming only where a source asks for it.
        final List<String> missing = absent.stream().filter(n -> namedByTheCourse(n)
                || notCompiled.values().stream().anyMatch(why -> why.contains("because " + n + " is missing"))).toList();
        return new Submission(into, modelNear(folder, root), inCourseOrder(impl), missing, sorted(copies), sorted(clashes), sorted(tests),
                notCompiled, outcome.errors(), temporary);
    }

    /**
     * "ShaderFactory did not compile, because Phong is missing from the submission (…: cannot find symbol
     * …)", "… because Phong did not (Phong.java:32:39: ';' expected)", with the error that started it, or
     * "ShaderFactory did not compile: …", with its own first error.
     */
    private static String notCompiledSentence(final String name, final List<String> absent,
            final Map<String, CompileError> firstErrors) {
        final String simple = CourseLayout.simpleName(name);
        final CompileError first = firstErrors.get(simple);
        if (first == null)
            return simple + " did not compile (see the compile errors)";
        for (final String other : absent)
            if (usesClass(first, other))
                return simple + " did not compile, because " + other + " is missing from the submission ("
                        + first.oneLine() + ")";
        for (final Map.Entry<String, CompileError> other : firstErrors.entrySet())
            if (!other.getKey().equals(simple) && usesClass(first, other.getKey()))
                return simple + " did not compile, because " + other.getKey() + " did not ("
                        + (other.getValue() == null ? first : other.getValue()).oneLine() + ")";
        return simple + " did not compile: " + first.oneLine();
    }

    /** Whether javac's error is that it cannot find the class. */
    private static boolean usesClass(final CompileError error, final String simpleName) {
        return error.message().matches("(?s).*symbol:\\s+class " + simpleName + "\\b.*");
    }

    /** Whether the impl class of that simple name is one whose name the course fixes. */
    private static boolean namedByTheCourse(final String simpleName) {
        return CourseLayout.REQUIRED.stream().anyMatch(r -> CourseLayout.simpleName(r).equals(simpleName));
    }

    /** The simple names of the impl classes neither present nor among those that failed to compile. */
    private static List<String> absent(final List<String> present, final Collection<String> failed) {
        final List<String> absent = new ArrayList<>();
        for (final String c : CourseLayout.IMPL)
            if (!present.contains(CourseLayout.simpleName(c)) && !failed.contains(c))
                absent.add(CourseLayout.simpleName(c));
        return absent;
    }

    /**
     * The course project's model: obj/bunny.obj in the folder of the sources or classes, or in one of its
     * parents up to the folder handed in.
     */
    private static Path modelNear(final Path folder, final Path root) {
        final Path top = folder.toAbsolutePath().normalize();
        for (Path p = root.toAbsolutePath().normalize(); p != null && p.startsWith(top); p = p.getParent()) {
            final Path bunny = p.resolve("obj").resolve("bunny.obj");
            if (Files.isRegularFile(bunny))
                return bunny;
        }
        return null;
    }

    private static void add(final List<String> list, final String name) {
        if (!list.contains(name))
            list.add(name);
    }

    private static List<String> inCourseOrder(final List<String> simpleNames) {
        return CourseLayout.IMPL.stream().map(CourseLayout::simpleName).filter(simpleNames::contains).toList();
    }

    private static List<String> sorted(final List<String> list) {
        return new ArrayList<>(new TreeSet<>(list));
    }

    /** The folder or jar of the classes the sandbox runs. */
    public Path classes() {
        return classes;
    }

    /** The project's own model of the course scene (its obj/bunny.obj), or null. */
    public Path model() {
        return model;
    }

    /** The simple names of the course's impl classes the submission has (compiled). */
    public List<String> implClasses() {
        return implClasses;
    }

    /**
     * The simple names of the impl classes it lacks (neither given nor among those that did not compile):
     * those the course names, and of the shapes and shaders a solution names as it likes, those its
     * sources ask for.
     */
    public List<String> missing() {
        return missing;
    }

    /** The simple names of the framework's classes it held copies of, which were left out. */
    public List<String> frameworkCopies() {
        return frameworkCopies;
    }

    /** The classes it held with the names of the tool's own, or in the tool's packages, which were left out. */
    public List<String> toolClashes() {
        return toolClashes;
    }

    /** Its JUnit tests, which the checks leave out. */
    public List<String> testsLeftOut() {
        return testsLeftOut;
    }

    /** The classes whose sources did not compile, each with its first error on one line. */
    public Map<String, String> notCompiled() {
        return notCompiled;
    }

    /** Every compile error, in javac's order. */
    public List<CompileError> compileErrors() {
        return compileErrors;
    }

    @Override
    public void close() throws IOException {
        for (final Path p : temporary)
            Scratch.delete(p);
    }
}
