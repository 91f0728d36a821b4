package raytracer.sandbox;

import java.io.BufferedReader;
import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.io.PrintStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Deque;
import java.util.List;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;

/**
 * The parent's side of a sandbox JVM ({@link SandboxMain}): starts it in its working folder with the
 * submission's classes, a memory limit and, where asked, the security manager; hands it the secret;
 * turns its signed lines into {@link Event}s and counts the lines that only look like them; asks it
 * where a task is; and ends it together with every process it started.
 */
public final class SandboxProcess implements AutoCloseable {

    /** A signed line: its kind (start, end, left, stuck, failed), its task and the rest; kind "exit" at the stream's end. */
    public record Event(String kind, String task, String text) {
        static Event parse(final String text) {
            final String[] words = text.split(" ", 3);
            return new Event(words[0], words.length > 1 ? words[1] : "", words.length > 2 ? words[2] : "");
        }
    }

    /**
     * What to run: the submission's classes (null: the tool itself) and the classes of it that did not
     * compile, its working folder and the files it may read besides, whether it is confined, the heap's
     * limit (e.g. "1g"; null: the JVM's default), and either an entry with its arguments and tasks or a
     * main with its arguments.
     */
    public record Spec(Path submission, Map<String, String> notCompiled, Path working, List<Path> readable,
            boolean confined, String heap, String entry, List<String> args, List<String> tasks, String main) {

        /** Tasks, each a call of entry(task, args). */
        public static Spec tasks(final Path submission, final Map<String, String> notCompiled, final Path working,
                final List<Path> readable, final boolean confined, final String heap, final String entry,
                final List<String> args, final List<String> tasks) {
            return new Spec(submission, notCompiled, working, readable, confined, heap, entry, args, tasks, null);
        }

        /** One run of main(args), in the working folder (the user's, for a command line of theirs). */
        public static Spec main(final Path submission, final Map<String, String> notCompiled, final Path working,
                final String main, final List<String> args) {
            return new Spec(submission, notCompiled, working, List.of(), false, null, null, args, List.of(), main);
        }
    }

    /** Lines of standard error kept to explain a JVM that ends early. */
    private static final int ERROR_LINES = 5;

    private final Process process;
    private final Writer control;
    private final BlockingQueue<Event> events = new LinkedBlockingQueue<>();
    private final Deque<String> errors = new ArrayDeque<>();
    private final List<String> forged = new ArrayList<>();
    private final List<Thread> copiers = new ArrayList<>();

    /** A folder of the parent's for the JVM's temporary files, deleted with it; null where its working folder holds them. */
    private final Path tmp;

    private SandboxProcess(final Process process, final Path tmp) {
        this.process = process;
        this.tmp = tmp;
        this.control = new OutputStreamWriter(process.getOutputStream(), StandardCharsets.UTF_8);
    }

    /**
     * Starts the JVM. In task mode its standard output is the protocol and its standard error is kept
     * (the last lines); in main mode both are copied to out and err, the signed lines taken out of err.
     */
    public static SandboxProcess start(final Spec spec, final OutputStream out, final PrintStream err)
            throws IOException {
        final List<String> command = new ArrayList<>();
        if (ProcessGroup.AVAILABLE)
            command.add(ProcessGroup.SETSID);
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        if (spec.heap() != null)
            command.add("-Xmx" + spec.heap());
        if (spec.confined())
            command.add(Confinement.ALLOW);
        // Its temporary files go where they are deleted with it: a task's into its folder (confined code may
        // write only there), a main's into a folder of the parent's, even when it is ended before it cleans up.
        final Path tmp = spec.main() == null ? spec.working().resolve("tmp") : Scratch.folder("raytracer-run");
        command.add("-Djava.io.tmpdir=" + tmp);
        if (spec.main() == null)
            // No task opens a window.
            command.add("-Djava.awt.headless=true");
        command.addAll(List.of("-cp", ownClassPath(),
                SandboxMain.class.getName(), "--working", spec.working().toAbsolutePath().toString()));
        if (spec.submission() != null)
            command.addAll(List.of("--submission", spec.submission().toAbsolutePath().toString()));
        spec.notCompiled().forEach((k, v) -> command.addAll(List.of("--not-compiled", k + "=" + v)));
        for (final Path r : spec.readable())
            command.addAll(List.of("--readable", r.toAbsolutePath().toString()));
        if (spec.confined())
            command.add("--confined");
        if (spec.main() != null) {
            command.addAll(List.of("--main", spec.main()));
            command.addAll(spec.args());
        } else {
            command.addAll(List.of("--entry", spec.entry()));
            for (final String a : spec.args())
                command.addAll(List.of("--arg", a));
            command.addAll(spec.tasks());
        }
        final SandboxProcess p;
        synchronized (AtExit.LOCK) {
            // Made and registered at once, so that a JVM's end sees it, and makes no folder it has deleted.
            AtExit.notEnding();
            if (spec.main() == null)
                Files.createDirectories(spec.working().resolve("tmp"));
            p = new SandboxProcess(new ProcessBuilder(command).directory(spec.working().toFile()).start(),
                    spec.main() == null ? null : tmp);
            AtExit.SANDBOXES.add(p);
        }
        final Process process = p.process;
        final SignedLines lines = new SignedLines(secret(p));
        if (spec.main() == null) {
            p.copiers.add(daemon(() -> p.readProtocol(process.getInputStream(), lines), "sandbox-protocol"));
            p.copiers.add(daemon(() -> p.keepErrors(process.getErrorStream()), "sandbox-errors"));
        } else {
            p.copiers.add(daemon(() -> copy(process.getInputStream(), out), "sandbox-out"));
            p.copiers.add(daemon(() -> p.filterErrors(process.getErrorStream(), err, lines), "sandbox-err"));
        }
        return p;
    }

    /** Hands the JVM its secret, the first line of its standard input. */
    private static String secret(final SandboxProcess p) throws IOException {
        final String secret = SignedLines.newSecret();
        p.control.write(secret + "\n");
        p.control.flush();
        return secret;
    }

    /** This JVM's class path, absolute, for the sandbox JVM (which runs the same tool). */
    private static String ownClassPath() {
        return Arrays.stream(System.getProperty("java.class.path").split(File.pathSeparator))
                .map(p -> Path.of(p).toAbsolutePath().toString()).collect(Collectors.joining(File.pathSeparator));
    }

    /** The next event, or null when none came within the time; an "exit" event once the JVM's output ended. */
    public Event next(final long timeoutNanos) throws InterruptedException {
        return events.poll(Math.max(0, timeoutNanos), TimeUnit.NANOSECONDS);
    }

    /** Asks the JVM where its running task is; it answers with a "stuck" event. */
    public void askWhere() {
        try {
            control.write(SandboxMain.WHERE + "\n");
            control.flush();
        } catch (final IOException e) {
            // The JVM is gone; there is nothing to ask.
        }
    }

    /** The lines that looked like the protocol's but were not signed with the secret. */
    public List<String> forged() {
        synchronized (forged) {
            return List.copyOf(forged);
        }
    }

    /** The last lines of the JVM's standard error (task mode), the JVM's own warnings left out. */
    public String errorTail() {
        synchronized (errors) {
            return String.join(" | ", errors);
        }
    }

    /** Waits for the JVM to end and for its output to be copied; its exit code. */
    public int waitFor() throws InterruptedException {
        final int code = process.waitFor();
        for (final Thread t : copiers)
            t.join(TimeUnit.SECONDS.toMillis(5));
        return code;
    }

    /** The exit code if the JVM ended within the time, else null. */
    public Integer exitCode(final long timeout, final TimeUnit unit) throws InterruptedException {
        return process.waitFor(timeout, unit) ? process.exitValue() : null;
    }

    /**
     * Ends the JVM and every process it started: its descendants, and on Linux every process of its
     * process group, which holds those that left the tree (a child whose parent ended first).
     */
    @Override
    public void close() throws InterruptedException {
        AtExit.SANDBOXES.remove(this);
        process.descendants().forEach(ProcessHandle::destroyForcibly);
        ProcessGroup.end(process.pid());
        process.destroyForcibly();
        process.waitFor();
        if (tmp != null)
            Scratch.deleteQuietly(tmp);
        try {
            control.close();
        } catch (final IOException e) {
            // Closing a pipe to a JVM that is gone.
        }
    }

    private void readProtocol(final InputStream in, final SignedLines lines) {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8))) {
            for (String line = r.readLine(); line != null; line = r.readLine())
                take(line, lines);
        } catch (final IOException e) {
            // The JVM was ended while we read: its output simply ends.
        }
        events.add(new Event("exit", "", ""));
    }

    private void take(final String line, final SignedLines lines) {
        try {
            final String text = lines.verify(line);
            if (text != null)
                events.add(Event.parse(text));
        } catch (final SignedLines.Forged e) {
            synchronized (forged) {
                forged.add(line);
            }
        }
    }

    private void keepErrors(final InputStream in) {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8))) {
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                if (line.startsWith("WARNING: ") || line.isBlank())
                    continue;
                synchronized (errors) {
                    errors.addLast(line);
                    if (errors.size() > ERROR_LINES)
                        errors.removeFirst();
                }
            }
        } catch (final IOException e) {
            // As in readProtocol.
        }
    }

    /**
     * Copies standard error as it comes (a progress line rewrites itself with carriage returns), except
     * lines that start with the protocol's prefix, which are taken as events.
     */
    private void filterErrors(final InputStream in, final PrintStream err, final SignedLines lines) {
        final StringBuilder held = new StringBuilder();
        // At a line's start, characters are held while they may still begin the prefix.
        enum Mode { START, PASS, PROTOCOL }
        Mode mode = Mode.START;
        try (InputStreamReader r = new InputStreamReader(in, StandardCharsets.UTF_8)) {
            for (int c = r.read(); c >= 0; c = r.read()) {
                final boolean end = c == '\n' || c == '\r';
                switch (mode) {
                    case PASS -> {
                        err.print((char) c);
                        if (end) {
                            err.flush();
                            mode = Mode.START;
                        }
                    }
                    case START -> {
                        held.append((char) c);
                        if (end || !SignedLines.PREFIX.startsWith(held.toString())) {
                            err.print(held);
                            held.setLength(0);
                            mode = end ? Mode.START : Mode.PASS;
                            if (end)
                                err.flush();
                        } else if (held.length() == SignedLines.PREFIX.length())
                            mode = Mode.PROTOCOL;
                    }
                    case PROTOCOL -> {
                        if (end) {
                            take(held.toString(), lines);
                            held.setLength(0);
                            mode = Mode.START;
                        } else
                            held.append((char) c);
                    }
                }
            }
            if (mode != Mode.PROTOCOL)
                err.print(held);
        } catch (final IOException e) {
            // As in readProtocol.
        }
        err.flush();
        events.add(new Event("exit", "", ""));
    }

    private static void copy(final InputStream from, final OutputStream to) {
        try {
            from.transferTo(to);
            to.flush();
        } catch (final IOException e) {
            // The JVM's output ends with it.
        }
    }

    private static Thread daemon(final Runnable r, final String name) {
        final Thread t = new Thread(r, name);
        t.setDaemon(true);
        t.start();
        return t;
    }
}
