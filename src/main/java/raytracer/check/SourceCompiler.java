package raytracer.check;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.stream.Stream;

import javax.tools.Diagnostic;
import javax.tools.DiagnosticCollector;
import javax.tools.ForwardingJavaFileManager;
import javax.tools.JavaCompiler;
import javax.tools.JavaFileManager;
import javax.tools.JavaFileObject;
import javax.tools.StandardJavaFileManager;
import javax.tools.StandardLocation;
import javax.tools.ToolProvider;

import raytracer.sandbox.CourseLayout;

/**
 * Compiles a submission's sources against the course's framework as the tool has it, without the
 * tool's own impl classes (a source that uses a Phong the submission lacks does not compile, as it
 * would not on the course's class path). What compiles is kept: a file with errors is left out and
 * the rest compiled again, until what is left compiles, so that one broken class costs the checks that
 * need it and not the whole submission.
 */
final class SourceCompiler {

    /** What came of it: every error, and the files left out for them. */
    record Outcome(List<CompileError> errors, Set<Path> failed) {
    }

    private SourceCompiler() {
    }

    /**
     * @param sources the files to compile
     * @param shownFrom the folder the error messages' paths are relative to
     * @param into    the folder for the classes
     * @throws IOException when this Java runtime has no compiler, or the files cannot be read
     */
    static Outcome compile(final List<Path> sources, final Path shownFrom, final Path into) throws IOException {
        final JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        if (javac == null)
            throw new IOException("this Java runtime has no compiler: run check with a JDK, or give compiled classes");
        final List<CompileError> errors = new ArrayList<>();
        final Set<Path> failed = new LinkedHashSet<>();
        final List<Path> left = new ArrayList<>(sources.stream().map(p -> p.toAbsolutePath().normalize()).toList());
        while (!left.isEmpty()) {
            final Map<Path, List<CompileError>> round = round(javac, left, shownFrom, into);
            if (round.isEmpty())
                break;
            round.values().forEach(errors::addAll);
            // Errors javac put on no file of these cost them all: nothing is known to compile.
            final Set<Path> out = left.stream().anyMatch(round::containsKey) ? round.keySet() : Set.copyOf(left);
            failed.addAll(out);
            left.removeAll(out);
            // A failed round may have written some classes; the next writes what compiles, afresh.
            clear(into);
        }
        return new Outcome(List.copyOf(errors), Collections.unmodifiableSet(failed));
    }

    /** One javac run; its errors by file (empty: it compiled). */
    private static Map<Path, List<CompileError>> round(final JavaCompiler javac, final List<Path> sources,
            final Path shownFrom, final Path into) throws IOException {
        final DiagnosticCollector<JavaFileObject> diagnostics = new DiagnosticCollector<>();
        try (StandardJavaFileManager standard = javac.getStandardFileManager(diagnostics, Locale.ROOT, null);
                JavaFileManager files = new FrameworkOnly(standard)) {
            final List<String> options = List.of("-d", into.toString(), "-cp", System.getProperty("java.class.path"),
                    "-proc:none", "-nowarn", "-encoding", "UTF-8", "-Xlint:none", "-implicit:none");
            javac.getTask(new StringWriter(), files, diagnostics, options, null,
                    standard.getJavaFileObjectsFromPaths(sources)).call();
        }
        final Map<Path, List<CompileError>> byFile = new LinkedHashMap<>();
        for (final Diagnostic<? extends JavaFileObject> d : diagnostics.getDiagnostics()) {
            if (d.getKind() != Diagnostic.Kind.ERROR)
                continue;
            final Path file = d.getSource() == null ? null : Path.of(d.getSource().toUri()).toAbsolutePath().normalize();
            // An error javac cannot place costs every file: nothing is known to compile.
            if (file == null) {
                for (final Path s : sources)
                    byFile.computeIfAbsent(s, k -> new ArrayList<>());
                byFile.get(sources.get(0)).add(new CompileError("", 0, 0, d.getMessage(Locale.ROOT), null));
                continue;
            }
            byFile.computeIfAbsent(file, k -> new ArrayList<>()).add(error(d, file, shownFrom));
        }
        return byFile;
    }

    private static CompileError error(final Diagnostic<? extends JavaFileObject> d, final Path file, final Path shownFrom)
            throws IOException {
        final Path base = shownFrom.toAbsolutePath().normalize();
        final Path abs = file.toAbsolutePath().normalize();
        final String shown = abs.startsWith(base) ? base.relativize(abs).toString() : abs.toString();
        String sourceLine = null;
        if (d.getLineNumber() > 0) {
            final List<String> lines = Files.readAllLines(file);
            if (d.getLineNumber() <= lines.size())
                sourceLine = lines.get((int) d.getLineNumber() - 1);
        }
        return new CompileError(shown, d.getLineNumber(), d.getColumnNumber(), d.getMessage(Locale.ROOT), sourceLine);
    }

    /** Empties the folder, which stays. */
    private static void clear(final Path dir) throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            for (final Path p : files.sorted(Comparator.reverseOrder()).toList())
                if (!p.equals(dir))
                    Files.delete(p);
        }
    }

    /** The class path as the course's framework: the tool's impl classes are not on it. */
    private static final class FrameworkOnly extends ForwardingJavaFileManager<StandardJavaFileManager> {

        FrameworkOnly(final StandardJavaFileManager files) {
            super(files);
        }

        @Override
        public Iterable<JavaFileObject> list(final Location location, final String packageName,
                final Set<JavaFileObject.Kind> kinds, final boolean recurse) throws IOException {
            final Iterable<JavaFileObject> all = super.list(location, packageName, kinds, recurse);
            if (location != StandardLocation.CLASS_PATH)
                return all;
            final List<JavaFileObject> kept = new ArrayList<>();
            for (final JavaFileObject f : all)
                if (f.getKind() != JavaFileObject.Kind.CLASS || !CourseLayout.isImpl(inferBinaryName(location, f)))
                    kept.add(f);
            return kept;
        }
    }
}
