package raytracer.sandbox;

import java.nio.file.Path;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * What is ended when this JVM ends, a Ctrl-C included, in this order: the sandboxes still running,
 * with every process they started, then the temporary folders still there (the sandboxes may be writing
 * into them until they end).
 */
final class AtExit {

    static final Set<SandboxProcess> SANDBOXES = ConcurrentHashMap.newKeySet();
    static final Set<Path> FOLDERS = ConcurrentHashMap.newKeySet();
    /** Held while a folder or a sandbox is made and registered, so that the end sees every one. */
    static final Object LOCK = new Object();
    /** Set when this JVM ends: from then on nothing new is made. */
    private static boolean ending;

    static {
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            synchronized (LOCK) {
                ending = true;
            }
            for (final SandboxProcess p : SANDBOXES)
                try {
                    p.close();
                } catch (final InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            for (final Path folder : FOLDERS)
                Scratch.deleteQuietly(folder);
        }, "raytracer-at-exit"));
    }

    private AtExit() {
    }

    /**
     * Refuses to make anything once the JVM ends (the caller holds {@link #LOCK}).
     *
     * @throws IllegalStateException when it ends
     */
    static void notEnding() {
        if (ending)
            throw new IllegalStateException("this run is ending");
    }
}
