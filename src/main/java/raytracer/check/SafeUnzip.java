package raytracer.check;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Enumeration;
import java.util.Locale;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;

/**
 * Unpacks a zip or jar a student handed in, refusing what could harm the machine: an entry whose path
 * leads outside the target folder, more than {@link #MAX_ENTRIES} entries, more than
 * {@link #MAX_BYTES} unpacked (counted as it is written, not as the archive claims).
 */
final class SafeUnzip {

    static final int MAX_ENTRIES = 20_000;
    static final long MAX_BYTES = 256L << 20;

    private SafeUnzip() {
    }

    /** Why an archive was not unpacked. */
    static final class Refused extends IOException {
        private static final long serialVersionUID = 1L;

        Refused(final String message) {
            super(message);
        }
    }

    /**
     * Unpacks the archive into the empty folder into.
     *
     * @throws Refused     when an entry leads outside the folder or a limit is passed
     * @throws IOException when the file is no archive
     */
    static void unpack(final Path archive, final Path into) throws IOException {
        unpack(archive, into, MAX_ENTRIES, MAX_BYTES);
    }

    /** {@link #unpack(Path, Path)} with other limits. */
    static void unpack(final Path archive, final Path into, final int maxEntries, final long maxBytes) throws IOException {
        final Path root = into.toAbsolutePath().normalize();
        long bytes = 0;
        int entries = 0;
        try (ZipFile zip = new ZipFile(archive.toFile())) {
            for (final Enumeration<? extends ZipEntry> all = zip.entries(); all.hasMoreElements();) {
                final ZipEntry e = all.nextElement();
                if (++entries > maxEntries)
                    throw new Refused("more than " + maxEntries + " entries");
                final String name = e.getName().replace('\\', '/');
                final Path target = root.resolve(name).normalize();
                if (name.startsWith("/") || name.contains(":") || !target.startsWith(root) || target.equals(root))
                    throw new Refused("the entry '" + name + "' leads outside the folder it is unpacked into");
                if (e.isDirectory()) {
                    Files.createDirectories(target);
                    continue;
                }
                Files.createDirectories(target.getParent());
                try (InputStream in = zip.getInputStream(e); OutputStream out = Files.newOutputStream(target)) {
                    final byte[] buffer = new byte[8192];
                    for (int n = in.read(buffer); n >= 0; n = in.read(buffer)) {
                        bytes += n;
                        if (bytes > maxBytes)
                            throw new Refused("more than " + String.format(Locale.ROOT, "%,d", maxBytes)
                                    + " bytes unpacked");
                        out.write(buffer, 0, n);
                    }
                }
            }
        }
    }
}
