package raytracer.app;

import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Collectors;

import raytracer.check.Submission;

/**
 * {@code render --impl PATH}: the same command line run again in a JVM of its own, the user's classes
 * (compiled, or sources compiled here) before the project's on its class path, as
 * {@code java -cp classes:raytracer.jar raytracer.core.def.Main} would run it. A project folder's
 * obj/bunny.obj is the model unless --model names one.
 */
final class ImplRun {

    private ImplRun() {
    }

    /**
     * Runs the render arguments (as given, with --impl among them) with the classes of impl; returns the
     * child's exit code, after copying what it printed.
     */
    static int render(final Path impl, final List<String> original, final boolean modelGiven, final PrintStream out,
            final PrintStream err) throws UsageException, IOException, InterruptedException {
        if (!Files.exists(impl))
            throw new UsageException("--impl " + impl + ": no such file or directory");
        try (Submission submission = Submission.isSources(impl) ? Submission.sources(impl) : Submission.compiled(impl)) {
            final List<String> args = withoutImpl(original);
            if (!modelGiven && submission.model() != null)
                args.addAll(List.of("--model", submission.model().toString()));
            final String own = Arrays.stream(System.getProperty("java.class.path").split(File.pathSeparator))
                    .map(p -> Path.of(p).toAbsolutePath().toString()).collect(Collectors.joining(File.pathSeparator));
            final List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                    .toString(), "-cp", submission.classes().toAbsolutePath() + File.pathSeparator + own,
                    "raytracer.core.def.Main"));
            command.addAll(args);
            final Process child = new ProcessBuilder(command).redirectInput(ProcessBuilder.Redirect.INHERIT).start();
            final Thread copyOut = copy(child.getInputStream(), out), copyErr = copy(child.getErrorStream(), err);
            final int code = child.waitFor();
            copyOut.join();
            copyErr.join();
            return code;
        } catch (final Submission.CompileException e) {
            throw new UsageException(e.found() ? "cannot compile " + impl + ":\n" + e.getMessage() : e.getMessage());
        }
    }

    /** The arguments without the subcommand's name and without --impl and its value. */
    private static List<String> withoutImpl(final List<String> original) {
        final List<String> args = new ArrayList<>();
        for (int i = 0; i < original.size(); i++) {
            final String a = original.get(i);
            if (a.equals("--impl"))
                i++;
            else if (!a.startsWith("--impl=") && !(args.isEmpty() && a.equals("render")))
                args.add(a);
        }
        return args;
    }

    private static Thread copy(final InputStream from, final OutputStream to) {
        final Thread t = new Thread(() -> {
            try {
                from.transferTo(to);
                to.flush();
            } catch (final IOException e) {
                // The child's output ends with it; nothing is left to copy.
            }
        }, "impl-output");
        t.setDaemon(true);
        t.start();
        return t;
    }
}
