package raytracer.provenance;

import java.net.URL;
import java.security.CodeSource;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ExecutionException;

/**
 * Where a failure lies for the person who has to fix it: the first frame of its stack trace in code
 * that is neither the project's nor the JDK's (a student's class before the project on the class
 * path), as file and line; the top frame where there is none. A message names that frame and the
 * failure's root cause, because the top frame is often inside the JDK or the project, far from the
 * line that went wrong.
 */
public final class Blame {

    private Blame() {
    }

    /** "java.lang.X: message at Class.method (File.java:12)", and ", caused by …" for a cause. */
    public static String describe(final Throwable thrown) {
        // A worker thread's failure arrives wrapped; what it says is the cause's.
        Throwable t = thrown;
        while ((t instanceof ExecutionException || t instanceof CompletionException) && t.getCause() != null)
            t = t.getCause();
        final StringBuilder b = new StringBuilder(t.toString());
        final StackTraceElement at = blamed(t);
        if (at != null)
            b.append(" at ").append(frame(at));
        Throwable root = t;
        while (root.getCause() != null && root.getCause() != root)
            root = root.getCause();
        if (root != t) {
            b.append(", caused by ").append(root);
            final StackTraceElement rootAt = blamed(root);
            if (rootAt != null)
                b.append(" at ").append(frame(rootAt));
        }
        return b.toString();
    }

    /**
     * Whether the throwable was thrown by code that is neither the project's nor the JDK's: the frame
     * nearest the throw outside the JDK is such code's (a student's class, for one).
     */
    public static boolean inForeignCode(final Throwable thrown) {
        final URL project = location(Blame.class);
        for (final StackTraceElement e : thrown.getStackTrace()) {
            final URL where = location(e.getClassName());
            if (where != null)
                return !where.equals(project);
        }
        return false;
    }

    /** "BVH.hit (BVH.java:72)" with the class's full name: the frame {@link #describe} names; null for no stack. */
    public static String at(final Throwable t) {
        final StackTraceElement e = blamed(t);
        return e == null ? null : frame(e);
    }

    private static StackTraceElement blamed(final Throwable t) {
        final StackTraceElement[] trace = t.getStackTrace();
        if (trace.length == 0)
            return null;
        final URL project = location(Blame.class);
        for (final StackTraceElement e : trace) {
            final URL where = location(e.getClassName());
            if (where != null && !where.equals(project))
                return e;
        }
        return trace[0];
    }

    private static String frame(final StackTraceElement e) {
        final String file = e.getFileName() == null ? "" : " (" + e.getFileName()
                + (e.getLineNumber() > 0 ? ":" + e.getLineNumber() : "") + ")";
        return e.getClassName() + "." + e.getMethodName() + file;
    }

    /** Where the named class was loaded from; null for the JDK's and for classes this loader cannot find. */
    private static URL location(final String className) {
        try {
            return location(Class.forName(className, false, Blame.class.getClassLoader()));
        } catch (final ClassNotFoundException | LinkageError e) {
            return null;
        }
    }

    private static URL location(final Class<?> c) {
        final CodeSource source = c.getProtectionDomain().getCodeSource();
        return source == null ? null : source.getLocation();
    }
}
