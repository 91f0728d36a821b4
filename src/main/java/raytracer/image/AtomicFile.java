package raytracer.image;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermission;
import java.util.concurrent.ThreadLocalRandom;

/**
 * Writes a file so that it is either its old self or complete: into a temporary file beside it,
 * moved into place at the end. An interrupted program (Ctrl-C, a kill) removes the temporary file on
 * its way out; a failed write leaves the target untouched. A symbolic link is followed and its
 * target written (the link stays); something that is not a regular file (a FIFO, a device) is
 * written into directly, never replaced. A new file gets the permissions the user's umask gives;
 * a replaced one keeps its own. A write-protected file ({@link #isWriteProtected}) is not replaced.
 */
public final class AtomicFile {

    /** Writes the content to the stream. */
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    /** Symbolic links followed at most, as the system's own limit on loops. */
    private static final int MAX_LINKS = 40;

    private AtomicFile() {
    }

    public static void write(final Path target, final Content content) throws IOException {
        if (isStream(target)) {
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(target, StandardOpenOption.WRITE),
                    1 << 16)) {
                content.writeTo(out);
            }
            return;
        }
        final Path file = Files.exists(target) ? target.toRealPath() : followLinks(target.toAbsolutePath());
        if (isWriteProtected(file))
            throw new IOException("the file is write-protected");
        final Path temp = createTemp(file);
        temp.toFile().deleteOnExit();
        try {
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(temp), 1 << 16)) {
                content.writeTo(out);
            }
            final PosixFileAttributeView posix = Files.getFileAttributeView(temp, PosixFileAttributeView.class);
            if (posix != null && Files.exists(file))
                posix.setPermissions(Files.getPosixFilePermissions(file));
            try {
                Files.move(temp, file, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (final AtomicMoveNotSupportedException e) {
                Files.move(temp, file, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(temp);
        }
    }

    /**
     * Whether the target is something that exists but is no file to replace: a FIFO, a device, or
     * a descriptor such as /dev/stdout (links are followed by the system).
     */
    public static boolean isStream(final Path target) {
        return Files.exists(target) && !Files.isRegularFile(target) && !Files.isDirectory(target);
    }

    /**
     * Whether an existing file must not be replaced: the user may not write it, or its mode gives its
     * owner no write permission ({@code chmod 444}), which even the superuser, whom the system lets
     * write anything, is meant to respect, as {@code rm} asks before removing such a file. Replacing
     * by a move needs only the directory's permission, so without this check such a file would be
     * replaced silently.
     */
    public static boolean isWriteProtected(final Path file) {
        if (!Files.isRegularFile(file))
            return false;
        if (!Files.isWritable(file))
            return true;
        try {
            final PosixFileAttributeView posix = Files.getFileAttributeView(file, PosixFileAttributeView.class);
            return posix != null && !posix.readAttributes().permissions().contains(PosixFilePermission.OWNER_WRITE);
        } catch (final IOException e) {
            return false;
        }
    }

    /** The file a chain of symbolic links ends at (which need not exist yet). */
    public static Path followLinks(final Path path) throws IOException {
        Path p = path;
        for (int hops = 0; Files.isSymbolicLink(p); hops++) {
            if (hops == MAX_LINKS)
                throw new IOException("too many levels of symbolic links at " + path);
            p = p.getParent().resolve(Files.readSymbolicLink(p)).normalize();
        }
        return p;
    }

    /** A new empty file beside target, created with the default (umask) permissions, unlike createTempFile's. */
    private static Path createTemp(final Path target) throws IOException {
        while (true) {
            final Path temp = target.resolveSibling(
                    "." + target.getFileName() + "." + Long.toHexString(ThreadLocalRandom.current().nextLong()) + ".tmp");
            try {
                return Files.createFile(temp);
            } catch (final FileAlreadyExistsException e) {
                // Another name, then.
            } catch (final IOException e) {
                throw new IOException("cannot create a temporary file in " + target.getParent() + " ("
                        + e.getClass().getSimpleName() + ")", e);
            }
        }
    }
}
