package raytracer.check.course;

import java.io.FileDescriptor;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import raytracer.provenance.Blame;

/**
 * The check JVM: runs the named checks one after the other against the classes on its class path
 * (the implementation's first) and reports each on standard output in the {@link Protocol}. Its
 * parent watches the clock and restarts it without the check that hung or killed it.
 *
 * <p>Arguments: {@code --model FILE --work DIR --large-obj FILE --size WxH NAME...}.
 */
public final class CheckProcess {

    private CheckProcess() {
    }

    public static void main(final String[] args) {
        // The protocol keeps the real standard output; whatever the implementation prints goes to
        // standard error, where it cannot be mistaken for a result.
        final PrintStream protocol = new PrintStream(new FileOutputStream(FileDescriptor.out), true,
                StandardCharsets.UTF_8);
        System.setOut(System.err);
        watchParent();
        final Map<String, Check> all = Catalog.byName();
        Path model = null, work = null, largeObj = null;
        int width = 0, height = 0;
        final List<String> names = new ArrayList<>();
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--model" -> model = Path.of(args[++i]);
                case "--work" -> work = Path.of(args[++i]);
                case "--large-obj" -> largeObj = Path.of(args[++i]);
                case "--size" -> {
                    final String[] wh = args[++i].split("x");
                    width = Integer.parseInt(wh[0]);
                    height = Integer.parseInt(wh[1]);
                }
                default -> names.add(args[i]);
            }
        }
        final Setup setup = new Setup(model, work, largeObj, width, height);
        for (final String name : names) {
            protocol.println(Protocol.start(name));
            protocol.println(Protocol.end(name, run(all.get(name), name, setup)));
        }
        // Threads an implementation left running must not keep this JVM alive.
        System.exit(0);
    }

    /**
     * Ends this JVM when the parent goes (its end of standard input closes), so that a check left
     * spinning does not outlive a check run that was interrupted.
     */
    private static void watchParent() {
        final Thread watch = new Thread(() -> {
            try {
                while (System.in.read() >= 0) {
                    // The parent writes nothing; only the end of the stream matters.
                }
            } catch (final IOException e) {
                // A broken pipe means the same as its end.
            }
            Runtime.getRuntime().halt(2);
        }, "check-parent-watch");
        watch.setDaemon(true);
        watch.start();
    }

    private static Verdict run(final Check check, final String name, final Setup setup) {
        if (check == null)
            return new Verdict(Status.ERROR, "no check is named " + name, Double.NaN);
        try {
            return check.body().run(setup);
        } catch (final Throwable t) {
            return new Verdict(Status.ERROR, "exception: " + Blame.describe(t), Double.NaN);
        }
    }
}
