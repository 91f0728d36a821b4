package raytracer.app;

import java.io.File;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.reflect.Method;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.management.DynamicMBean;
import javax.management.JMException;
import javax.management.ObjectName;

import com.sun.management.HotSpotDiagnosticMXBean;

/**
 * The JIT policy of a render run as its own process. HotSpot's optimising compiler (C2) spends a
 * short render's worth of CPU compiling its hot code, and on a machine of two cores it takes that
 * time from the render threads; its first tier (C1) compiles at once, to slower code. Measured whole
 * (the start-up pairs in docs/bench/README.md), C1 alone is the faster up to renders of several
 * seconds. So for a render of at most {@link #SHORT_SAMPLES} samples the command line asks the JVM,
 * through its DiagnosticCommand MBean (what {@code jcmd Compiler.directives_add} does), to compile
 * nothing with C2 from then on: from the start where the model is at most {@link #SHORT_MODEL_BYTES},
 * else only once the scene is read and compiled, which C2 does faster for a large model. A longer
 * render keeps the JIT's defaults. Java's float arithmetic is the same in every tier, so the pixels
 * are too.
 *
 * <p>Asking takes a while (the more where the platform MBean server has to start: where the jar's
 * manifest does not open the MBean's factory), so it starts with the process and runs in the
 * background while the command line is read and the scene loads. Where the MBean or a temporary
 * file is not to be had, the JIT keeps its defaults, which changes nothing but the time.
 */
final class ShortRunJit {

    /** Renders of at most this many samples are short (640 × 480 at 10 × 10 is 30.7 million). */
    static final long SHORT_SAMPLES = 32_000_000L;
    /**
     * Models of at most this many bytes are read and built with C1 alone; above it (a million
     * triangles is 41 MB) C2's faster parsing and tree building make up for its compiling.
     */
    static final long SHORT_MODEL_BYTES = 32L << 20;
    /** Every method: C2 excluded, so HotSpot compiles it with C1 alone (its tier 1). */
    private static final String DIRECTIVE = "[ { match: \"*.*\", c2: { Exclude: true } } ]";

    private final Thread installer;
    private volatile boolean installed;
    /** Whether the directive waits for the render ({@link #renderStarts}): the model is large. */
    private final boolean deferred;
    private boolean shortRender;

    private ShortRunJit(final boolean deferred) {
        this.deferred = deferred;
        // Deferred, the thread only gets the MBean ready (the JDK's management library, or the
        // platform MBean server where the factory is not open to us), so that asking later is quick.
        installer = new Thread(deferred ? ShortRunJit::prepare : this::install, "jit-policy");
        installer.setDaemon(true);
        installer.start();
    }

    /**
     * The policy of a command line that renders (names no other subcommand, nor asks for help or the
     * version), else null: for a model of at most {@link #SHORT_MODEL_BYTES} it starts asking for C1
     * alone, in the background; {@link #settle} decides again before the scene is compiled, and
     * {@link #renderStarts} before the render.
     */
    static ShortRunJit startFor(final String[] args) {
        if (!Cli.rendersOnly(args))
            return null;
        for (int i = 0; i < args.length; i++) {
            final String model = args[i].startsWith("--model=") ? args[i].substring("--model=".length())
                    : args[i].equals("--model") && i + 1 < args.length ? args[i + 1] : null;
            if (model != null && new File(model).length() > SHORT_MODEL_BYTES)
                return new ShortRunJit(true);
        }
        return new ShortRunJit(false);
    }

    static boolean isShort(final long samples) {
        return samples <= SHORT_SAMPLES;
    }

    /**
     * Called once the render's real size is known, before it starts. A short render starts at once
     * (the directive lands while its code is still at the first tiers); for a long one after all (a
     * scene file's own size) the directive is taken back first, and only the code compiled until
     * then (command line and loading) keeps C1's code.
     */
    void settle(final long samples) {
        shortRender = isShort(samples);
        if (shortRender || deferred || !installerDone())
            return;
        if (installed)
            invoke("compilerDirectivesRemove", new Object[0], new String[0]);
    }

    /**
     * Called once the scene is compiled, as the render starts: for a short render of a large model,
     * asks for C1 alone now. The render's own code has not reached C2 yet, so it runs C1's code,
     * while the reading and building of the model kept C2's.
     */
    void renderStarts() {
        if (!deferred || !shortRender || !installerDone())
            return;
        install();
    }

    /** Waits for the policy's thread; false (the interrupt kept) where this thread is interrupted meanwhile. */
    private boolean installerDone() {
        try {
            installer.join();
            return true;
        } catch (final InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }

    private void install() {
        Path file = null;
        try {
            file = Files.createTempFile("raytracer-jit-", ".json");
            // The process may exit (a usage error) while this daemon thread still waits for the MBean.
            file.toFile().deleteOnExit();
            Files.writeString(file, DIRECTIVE);
            final Object said = invoke("compilerDirectivesAdd", new Object[] { new String[] { file.toString() } },
                    new String[] { String[].class.getName() });
            installed = said != null && said.toString().contains("added");
        } catch (final IOException e) {
            // No temporary file: the JIT keeps its defaults.
        } finally {
            if (file != null)
                try {
                    Files.deleteIfExists(file);
                } catch (final IOException e) {
                    // deleteOnExit has it.
                }
        }
    }

    /** Starts what {@link #invoke} will need: the direct factory, or else the platform MBean server. */
    private static void prepare() {
        try {
            if (directDiagnosticCommand() == null)
                ManagementFactory.getPlatformMBeanServer();
        } catch (final RuntimeException | LinkageError e) {
            // Asking later will find nothing either; the JIT keeps its defaults.
        }
    }

    /** The DiagnosticCommand operation's answer, or null where there is no such MBean or operation. */
    private static Object invoke(final String operation, final Object[] arguments, final String[] signature) {
        try {
            final DynamicMBean direct = directDiagnosticCommand();
            if (direct != null)
                return direct.invoke(operation, arguments, signature);
            return ManagementFactory.getPlatformMBeanServer().invoke(
                    new ObjectName("com.sun.management:type=DiagnosticCommand"), operation, arguments, signature);
        } catch (final JMException | RuntimeException | LinkageError e) {
            return null;
        }
    }

    /**
     * The DiagnosticCommand MBean without the platform MBean server, whose start is slower than the
     * rest of the request: reached through the JDK's own factory, which the jar's manifest opens to
     * the project ({@link raytracer.provenance.Release#OPENS}, honoured by {@code java -jar}). Null
     * where that is not open or not there (another class path, another JDK); the caller then asks
     * the server.
     */
    private static DynamicMBean directDiagnosticCommand() {
        try {
            // Loads the JDK's management library, which the factory's MBean needs.
            ManagementFactory.getPlatformMXBean(HotSpotDiagnosticMXBean.class);
            final Method factory = Class.forName("com.sun.management.internal.DiagnosticCommandImpl")
                    .getDeclaredMethod("getDiagnosticCommandMBean");
            factory.setAccessible(true);
            return (DynamicMBean) factory.invoke(null);
        } catch (final ReflectiveOperationException | RuntimeException | LinkageError e) {
            return null;
        }
    }
}
