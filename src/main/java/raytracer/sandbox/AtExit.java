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

    static {
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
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
}
