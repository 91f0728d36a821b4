package raytracer.app;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;

import raytracer.check.CompileError;
import raytracer.check.Submission;
import raytracer.sandbox.SandboxProcess;
import raytracer.sandbox.StuckThreads;

/**
 * {@code render --impl PATH}: the same command line run again in a sandbox JVM ({@link SandboxProcess})
 * on the user's classes (compiled, or sources compiled here): this tool's Main and framework, the
 * user's impl classes, as the course's class path would run them, but never the user's copies of the
 * framework (an Eclipse bin/ carries the course's Main too). A project folder's obj/bunny.obj is the
 * model unless --model names one. The run has a time limit, after which the user is told where their
 * code was.
 */
final class ImplRun {

    /** The course's Main, which is this tool's: named, not referenced, since it runs the command line this is part of. */
    private static final String MAIN = "raytracer.core.def.Main";
    /** How long the sandbox may take to say where the user's code is, once the time is up. */
    private static final long WHERE_SECONDS = 5;

    private ImplRun() {
    }

    /**
     * Runs the render arguments (as given, with --impl among them) with the classes of impl; returns the
     * child's exit code, after copying what it printed.
     */
    static int render(final Path impl, final List<String> original, final boolean modelGiven, final double timeout,
            final boolean quiet, final PrintStream out, final PrintStream err)
            throws UsageException, IOException, InterruptedException {
        if (!Files.exists(impl))
            throw new UsageException("--impl " + impl + ": no such file or directory");
        final Submission submission;
        try {
            submission = Submission.open(impl);
        } catch (final Submission.NotGradable e) {
            throw new UsageException("--impl " + impl + ": " + (e.unreadable() ? "" : "nothing to render with: ")
                    + e.getMessage());
        }
        // Its folders are Scratch's: deleted at the end, and at a Ctrl-C by the JVM's end.
        try {
            if (!submission.compileErrors().isEmpty()) {
                for (final CompileError e : submission.compileErrors())
                    err.print(e.shown());
                throw new UsageException("cannot compile " + impl + ": " + submission.compileErrors().size()
                        + (submission.compileErrors().size() == 1 ? " error" : " errors") + " (above)");
            }
            if (!quiet) {
                notes(submission, err);
                err.println("raytracer: rendering with your " + String.join(", ", submission.implClasses())
                        + " in a JVM of their own, for at most " + seconds(timeout) + " (--timeout)");
            }
            final List<String> args = withoutImpl(original);
            if (!modelGiven && submission.model() != null)
                args.addAll(List.of("--model", submission.model().toString()));
            if (!quiet && System.console() != null && !args.contains("--progress"))
                args.add("--progress");
            // The sandbox runs where this command runs, so that relative paths mean the same.
            final SandboxProcess.Spec spec = SandboxProcess.Spec.main(submission.classes(), submission.notCompiled(),
                    Path.of("").toAbsolutePath(), MAIN, args);
            try (SandboxProcess child = SandboxProcess.start(spec, out, err)) {
                final Integer code = child.exitCode((long) (timeout * 1e9), TimeUnit.NANOSECONDS);
                if (code != null) {
                    child.waitFor();
                    return code;
                }
                err.println("raytracer: time-out after " + seconds(timeout) + " (--timeout): " + where(child));
                return RenderCommand.FAILED;
            }
        } finally {
            close(submission);
        }
    }

    /** What the user should know before the picture: what of theirs is left out, what they lack. */
    private static void notes(final Submission s, final PrintStream err) {
        if (!s.frameworkCopies().isEmpty())
            err.println("raytracer: your copies of " + s.frameworkCopies().size() + " framework classes are left out, "
                    + "the tool's are used: " + String.join(", ", s.frameworkCopies()));
        if (!s.toolClashes().isEmpty())
            err.println("raytracer: left out, as named like the tool's own classes: " + String.join(", ", s.toolClashes()));
        if (!s.missing().isEmpty())
            err.println("raytracer: warning: missing from your classes: " + String.join(", ", s.missing()));
    }

    private static String where(final SandboxProcess child) throws InterruptedException {
        child.askWhere();
        final long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(WHERE_SECONDS);
        for (SandboxProcess.Event e = child.next(until - System.nanoTime()); e != null;
                e = child.next(until - System.nanoTime()))
            if (e.kind().equals("stuck"))
                return StuckThreads.Report.decode(e.text()).text();
        return "the JVM did not say where your code was";
    }

    private static void close(final Submission s) {
        try {
            s.close();
        } catch (final IOException e) {
            // Left in the temporary folder as raytracer-*; nothing else is lost.
        }
    }

    /** The arguments without the subcommand's name and without --impl, --timeout and their values. */
    private static List<String> withoutImpl(final List<String> original) {
        final List<String> args = new ArrayList<>();
        for (int i = 0; i < original.size(); i++) {
            final String a = original.get(i);
            if (a.equals("--impl") || a.equals("--timeout"))
                i++;
            else if (!a.startsWith("--impl=") && !a.startsWith("--timeout=") && !(args.isEmpty() && a.equals("render")))
                args.add(a);
        }
        return args;
    }

    private static String seconds(final double s) {
        return s == Math.rint(s) ? String.format(Locale.ROOT, "%.0f s", s) : String.format(Locale.ROOT, "%.1f s", s);
    }
}
