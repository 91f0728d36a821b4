package raytracer.sandbox;

import java.io.BufferedReader;
import java.io.FileDescriptor;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.Permissions;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;

/**
 * The sandbox JVM's main: runs tasks on a submission's classes, each task in a fresh
 * {@link SandboxLoader} and a thread group of its own, confined when asked, and reports each on
 * standard output in {@link SignedLines}: "start TASK", "end TASK RESULT", "left TASK TEXT" (threads the
 * task left running; the JVM then waits to be ended, so that they cannot touch the next task), "stuck
 * TASK REPORT" (where the task is, when the parent asks), "failed TASK TEXT" (the task could not be
 * run), and "done" once every task has run. It never ends itself: the parent ends it.
 *
 * <p>Standard input carries the secret (its first line), then the parent's requests ("where": sample the
 * running task); its end, the parent's end, ends this JVM. Arguments: {@code [--submission PATH]
 * [--not-compiled CLASS=ERROR]... --working DIR [--readable PATH]... [--confined] (--entry CLASS.METHOD
 * [--arg X]... TASK... | --main CLASS ARG...)}. An entry is {@code static String METHOD(String task,
 * String[] args)}; a main is run once, its output its own, and only "stuck" lines (on standard error)
 * are the protocol's.
 */
public final class SandboxMain {

    /** The parent's request to say where the running task is. */
    public static final String WHERE = "where";
    /** How long threads a task started may take to end after it, before they count as left running. */
    private static final long SETTLE_MILLIS = 500;

    private final PrintStream protocol;
    private final SignedLines lines;
    private volatile ThreadGroup running;
    private volatile SandboxLoader loader;
    private volatile String task = "";

    private SandboxMain(final PrintStream protocol, final SignedLines lines) {
        this.protocol = protocol;
        this.lines = lines;
    }

    public static void main(final String[] args) throws Exception {
        final BufferedReader control = new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8));
        final String secret = control.readLine();
        if (secret == null)
            return;
        final Options o = Options.parse(args);
        final PrintStream protocol = o.main == null
                ? new PrintStream(new FileOutputStream(FileDescriptor.out), true, StandardCharsets.UTF_8)
                : System.err;
        if (o.main == null)
            // What the submission prints goes to standard error, where it cannot be taken for a verdict.
            System.setOut(System.err);
        final SandboxMain main = new SandboxMain(protocol, new SignedLines(secret));
        main.listen(control);
        final ClassSource submission = o.submission == null ? null : ClassSource.open(o.submission);
        final Permissions permissions = submission == null ? new Permissions()
                : Confinement.forSubmission(o.working, o.readable, o.submission, packages(submission));
        if (o.confined)
            Confinement.install();
        if (o.main != null) {
            main.runMain(submission, permissions, o);
            return;
        }
        for (final String name : o.tasks)
            if (!main.runTask(name, submission, permissions, o))
                main.waitToBeEnded();
        main.protocol.println(main.lines.sign("done"));
        main.waitToBeEnded();
    }

    /**
     * Waits for the parent to end this JVM, which it does with every process the tasks started: a JVM
     * that ended itself would leave them to the system, out of the parent's reach.
     */
    private void waitToBeEnded() throws InterruptedException {
        while (true)
            Thread.sleep(Long.MAX_VALUE);
    }

    /** The packages the submission's code may use: the course's, and those its own classes are in. */
    private static Set<String> packages(final ClassSource submission) {
        final Set<String> packages = new TreeSet<>(CourseLayout.PACKAGES);
        final ClassLoader tool = SandboxMain.class.getClassLoader();
        for (final String c : submission.classNames())
            if (ClassRole.of(c, n -> ClassRole.toolHas(tool, n)) == ClassRole.OWN)
                packages.add(CourseLayout.packageOf(c));
        return packages;
    }

    /** Answers the parent's requests; ends the JVM when the parent goes. */
    private void listen(final BufferedReader control) {
        final Thread t = new Thread(() -> {
            try {
                for (String line = control.readLine(); line != null; line = control.readLine())
                    if (line.equals(WHERE))
                        where();
            } catch (final IOException e) {
                // A broken pipe means the parent is gone, as the end of the stream does.
            } catch (final InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            Runtime.getRuntime().halt(2);
        }, "sandbox-control");
        t.setDaemon(true);
        t.start();
    }

    private void where() throws InterruptedException {
        final ThreadGroup group = running;
        final SandboxLoader l = loader;
        if (group == null || l == null)
            return;
        final StuckThreads.Report report = StuckThreads.sample(group, name -> l.isSubmittedName(name));
        protocol.println(lines.sign("stuck " + task + " " + report.encode()));
    }

    /** Runs one task in a fresh loader; false when it left threads running, so that this JVM must be ended. */
    private boolean runTask(final String name, final ClassSource submission, final Permissions permissions,
            final Options o) throws InterruptedException {
        final SandboxLoader l = new SandboxLoader(SandboxMain.class.getClassLoader(), submission, permissions,
                o.notCompiled);
        final ThreadGroup group = new ThreadGroup("task " + name);
        final String[] result = new String[1];
        final Thread thread = new Thread(group, () -> {
            try {
                final int dot = o.entry.lastIndexOf('.');
                final Method m = l.loadClass(o.entry.substring(0, dot)).getMethod(o.entry.substring(dot + 1),
                        String.class, String[].class);
                result[0] = "end " + name + " " + m.invoke(null, name, o.args.toArray(String[]::new));
            } catch (final InvocationTargetException e) {
                result[0] = "failed " + name + " " + e.getCause();
            } catch (final ReflectiveOperationException | RuntimeException | LinkageError e) {
                result[0] = "failed " + name + " " + e;
            }
        }, "task " + name);
        task = name;
        loader = l;
        running = group;
        watch(group, l);
        protocol.println(lines.sign("start " + name));
        thread.start();
        thread.join();
        protocol.println(lines.sign(result[0] == null ? "failed " + name + " the task ended without a result" : result[0]));
        final String left = leftRunning(group, l);
        running = null;
        if (left == null)
            return true;
        protocol.println(lines.sign("left " + name + " " + left));
        return false;
    }

    @SuppressWarnings("removal")
    private static void watch(final ThreadGroup group, final SandboxLoader l) {
        if (System.getSecurityManager() instanceof ConfiningSecurityManager sm)
            sm.watch(group, l);
    }

    /** The threads the task left running once they had time to end, described; null when there are none. */
    @SuppressWarnings("removal")
    private static String leftRunning(final ThreadGroup group, final SandboxLoader l) throws InterruptedException {
        final long until = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(SETTLE_MILLIS);
        Thread[] all;
        int n;
        do {
            all = new Thread[group.activeCount() * 2 + 16];
            n = group.enumerate(all, true);
            if (n == 0)
                return null;
            Thread.sleep(20);
        } while (System.nanoTime() < until);
        int daemons = 0;
        final Map<String, Integer> where = new LinkedHashMap<>();
        for (int i = 0; i < n; i++) {
            if (all[i].isDaemon())
                daemons++;
            final String at = StuckThreads.submissionFrame(all[i].getStackTrace(), l::isSubmittedName);
            where.merge(at.isEmpty() ? "outside your code" : "at " + at, 1, Integer::sum);
        }
        final List<String> parts = new ArrayList<>();
        where.forEach((k, v) -> parts.add(StuckThreads.count(v) + " " + k));
        String started = "";
        if (System.getSecurityManager() instanceof ConfiningSecurityManager sm && !sm.threadsStarted().isEmpty()) {
            final List<String> sites = new ArrayList<>();
            sm.threadsStarted().forEach((k, v) -> sites.add(k + " " + StuckThreads.count(v) + (v == 1 ? " time" : " times")));
            started = "; your code started threads at " + String.join(", ", sites);
        }
        return StuckThreads.count(n) + (n == 1 ? " thread" : " threads") + " running (" + String.join(", ", parts) + ", "
                + StuckThreads.count(n - daemons) + " not daemon" + ")" + started;
    }

    /** Runs a main once (the tool's, with the submission's classes), its output its own. */
    private void runMain(final ClassSource submission, final Permissions permissions, final Options o)
            throws Exception {
        final SandboxLoader l = new SandboxLoader(SandboxMain.class.getClassLoader(), submission, permissions,
                o.notCompiled);
        final ThreadGroup group = Thread.currentThread().getThreadGroup();
        task = "main";
        loader = l;
        running = group;
        Thread.currentThread().setContextClassLoader(l);
        final Method main = l.loadClass(o.main).getMethod("main", String[].class);
        try {
            main.invoke(null, (Object) o.args.toArray(String[]::new));
        } catch (final InvocationTargetException e) {
            throw e.getCause() instanceof Exception x ? x : e;
        }
    }

    /** The command line. */
    private static final class Options {
        Path submission, working;
        final List<Path> readable = new ArrayList<>();
        final Map<String, String> notCompiled = new LinkedHashMap<>();
        boolean confined;
        String entry, main;
        final List<String> args = new ArrayList<>(), tasks = new ArrayList<>();

        static Options parse(final String[] a) {
            final Options o = new Options();
            for (int i = 0; i < a.length; i++) {
                switch (a[i]) {
                    case "--submission" -> o.submission = Path.of(a[++i]);
                    case "--working" -> o.working = Path.of(a[++i]);
                    case "--readable" -> o.readable.add(Path.of(a[++i]));
                    case "--not-compiled" -> {
                        final String[] kv = a[++i].split("=", 2);
                        o.notCompiled.put(kv[0], kv.length > 1 ? kv[1] : "");
                    }
                    case "--confined" -> o.confined = true;
                    case "--entry" -> o.entry = a[++i];
                    case "--arg" -> o.args.add(a[++i]);
                    case "--main" -> {
                        o.main = a[++i];
                        o.args.addAll(List.of(a).subList(i + 1, a.length));
                        i = a.length;
                    }
                    default -> o.tasks.add(a[i]);
                }
            }
            if (o.working == null)
                o.working = Path.of("").toAbsolutePath();
            return o;
        }
    }
}
