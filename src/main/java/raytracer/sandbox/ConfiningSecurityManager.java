package raytracer.sandbox;

import java.security.AccessControlContext;
import java.security.AccessControlException;
import java.security.AccessController;
import java.security.Permission;
import java.security.PrivilegedAction;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The JDK's security manager, which checks the permissions of every class on the stack, and which
 * counts, besides, the threads the submission's code starts, where it starts them, and stops it past
 * {@link #MAX_THREADS} live ones: a task that starts threads without end should fail with its line
 * named, not take the machine's memory.
 */
@SuppressWarnings("removal")
final class ConfiningSecurityManager extends SecurityManager {

    /**
     * Threads the submission may have alive at once in one JVM: room for a BVH that builds every node's
     * children on a pool of its own (a course solution did, about 2,500 threads for the bunny), not for
     * one that starts threads without end.
     */
    static final int MAX_THREADS = 4096;

    /** A permission the tool's code has (it has all) and the submission's has not: its check tells them apart. */
    private static final Permission TOOL_ONLY = new RuntimePermission("raytracer.tool");

    private static final ThreadLocal<Boolean> COUNTING = ThreadLocal.withInitial(() -> false);

    /** Where the submission's code started threads, and how many, since the last {@link #threadsStarted()}. */
    private final Map<String, AtomicInteger> started = new ConcurrentHashMap<>();
    private volatile ThreadGroup watched;
    private volatile SandboxLoader loader;

    /** Thread constructors ask this of the group the new thread goes into. */
    @Override
    public void checkAccess(final ThreadGroup g) {
        super.checkAccess(g);
        if (COUNTING.get() || !submissionOnStack())
            return;
        final ThreadGroup group = watched;
        if (group != null && group.activeCount() >= MAX_THREADS)
            throw new SecurityException(Confinement.LIMIT + " the submission at most " + MAX_THREADS + " threads at once");
        final SandboxLoader l = loader;
        if (l == null)
            return;
        final StackTraceElement[] stack = Thread.currentThread().getStackTrace();
        COUNTING.set(true);
        try {
            // This manager's own work, though the submission's code is on the stack.
            AccessController.doPrivileged((PrivilegedAction<Void>) () -> {
                started.computeIfAbsent(StuckThreads.submissionFrame(stack, l::isSubmittedName), k -> new AtomicInteger())
                        .incrementAndGet();
                return null;
            });
        } finally {
            COUNTING.set(false);
        }
    }

    /** Whether a class of the submission's is on the calling thread's stack. */
    private static boolean submissionOnStack() {
        final AccessControlContext context = AccessController.getContext();
        try {
            context.checkPermission(TOOL_ONLY);
            return false;
        } catch (final AccessControlException e) {
            return true;
        }
    }

    /** From now on, the group whose live threads count against the limit (a task's), and its loader. */
    void watch(final ThreadGroup group, final SandboxLoader taskLoader) {
        watched = group;
        loader = taskLoader;
        started.clear();
    }

    /** Where the submission started threads since the task began, and how many: "BVH.buildBVH (BVH.java:40) 1,024 times". */
    Map<String, Integer> threadsStarted() {
        final Map<String, Integer> copy = new TreeMap<>();
        started.forEach((k, v) -> copy.put(k, v.get()));
        return copy;
    }
}
