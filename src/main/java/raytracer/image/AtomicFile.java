package raytracer.image;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;

/**
 * Writes a file so that it is either its old self or complete: into a temporary file beside it,
 * moved into place at the end. An interrupted program (Ctrl-C, a kill) removes the temporary file on
 * its way out; a failed write leaves the target untouched.
 */
public final class AtomicFile {

    /** Writes the content into the given (temporary) file. */
    public interface Content {
        void writeTo(Path file) throws IOException;
    }

    private AtomicFile() {
    }

    public static void write(final Path target, final Content content) throws IOException {
        final Path absolute = target.toAbsolutePath();
        final Path temp;
        try {
            temp = Files.createTempFile(absolute.getParent(), "." + absolute.getFileName(), ".tmp");
        } catch (final IOException e) {
            throw new IOException("cannot create a temporary file in " + absolute.getParent() + " ("
                    + e.getClass().getSimpleName() + ")", e);
        }
        temp.toFile().deleteOnExit();
        try {
            content.writeTo(temp);
            // Temporary files are private to their owner; the result should be an ordinary file.
            final PosixFileAttributeView posix = Files.getFileAttributeView(temp, PosixFileAttributeView.class);
            if (posix != null)
                posix.setPermissions(Files.exists(absolute) ? Files.getPosixFilePermissions(absolute)
                        : PosixFilePermissions.fromString("rw-r--r--"));
            try {
                Files.move(temp, absolute, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (final AtomicMoveNotSupportedException e) {
                Files.move(temp, absolute, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(temp);
        }
    }
}
