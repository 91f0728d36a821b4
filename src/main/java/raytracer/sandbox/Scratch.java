package raytracer.sandbox;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;

/**
 * Temporary folders for what is handed in and checked (unpacked archives, compiled classes, the checks'
 * working folders), gone on every exit: deleted when done with, and, at a Ctrl-C or any other end of
 * this JVM, after the sandboxes still running have been ended.
 */
public final class Scratch {

    private Scratch() {
    }

    /** A new empty folder in the system's temporary folder, named prefix-…. */
    public static Path folder(final String prefix) throws IOException {
        synchronized (AtExit.LOCK) {
            AtExit.notEnding();
            final Path p = Files.createTempDirectory(prefix + "-");
            AtExit.FOLDERS.add(p);
            return p;
        }
    }

    /** Deletes the folder and everything in it. */
    public static void delete(final Path folder) throws IOException {
        if (Files.exists(folder))
            try (Stream<Path> files = Files.walk(folder)) {
                for (final Path p : files.sorted(Comparator.reverseOrder()).toList())
                    Files.deleteIfExists(p);
            }
        AtExit.FOLDERS.remove(folder);
    }

    /** {@link #delete}, where a failure leaves the folder for the system's clean-up. */
    public static void deleteQuietly(final Path folder) {
        try {
            delete(folder);
        } catch (final IOException e) {
            // Left as raytracer-* in the temporary folder; nothing of the user's is lost.
        }
    }
}
