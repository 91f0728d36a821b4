package raytracer.app;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

import raytracer.image.AtomicFile;
import raytracer.image.Pfm;
import raytracer.image.Png;
import raytracer.render.RenderLimits;

/**
 * Where the picture goes and in which format: a file (as its name says, or as --format says), or
 * standard output for "-". Checked before any work; written at the end.
 */
final class ImageOutput {

    private final Path path;
    private final String format;
    private final OutputStream stdout;

    /** The output named path, checked; asked is --format's value (null: none). */
    ImageOutput(final Path path, final String asked, final OutputStream stdout) throws UsageException {
        this.path = path;
        this.stdout = stdout;
        if (!toStdout() && Files.isDirectory(path))
            throw new UsageException("cannot write '" + path + "': it is a directory");
        this.format = format(asked == null ? null : asked.toLowerCase(Locale.ROOT), asked);
        if (!toStdout())
            checkWritable();
    }

    /** Whether the picture goes to standard output (the report then goes to standard error). */
    boolean toStdout() {
        return path.toString().equals("-");
    }

    /** Whether linear floats are written (PFM), not 8-bit pixels (PNG). */
    boolean linear() {
        return format.equals("pfm");
    }

    /** The bytes a pixel takes while it is rendered and written. */
    int bytesPerPixel() {
        return linear() ? RenderLimits.PFM_BYTES : RenderLimits.PNG_BYTES;
    }

    /** How the report names the output. */
    String describe() {
        return toStdout() ? "standard output" : path.toString();
    }

    Path path() {
        return path;
    }

    void writePng(final int[] rgb, final int width, final int height) throws IOException {
        if (toStdout()) {
            Png.write(rgb, width, height, stdout);
            stdout.flush();
        } else {
            Png.writeAtomically(rgb, width, height, path);
        }
    }

    void writePfm(final float[] rgb, final int width, final int height) throws IOException {
        if (toStdout()) {
            Pfm.write(rgb, width, height, stdout);
            stdout.flush();
        } else {
            Pfm.writeAtomically(rgb, width, height, path);
        }
    }


    /**
     * The format to write: the one --format names, which the output's name must not contradict, or
     * the one the name's extension says; standard output, FIFOs and devices take PNG by default.
     */
    private String format(final String asked, final String written) throws UsageException {
        if (asked != null && !asked.equals("png") && !asked.equals("pfm"))
            throw new UsageException("option '--format' takes 'png' or 'pfm', got '" + written + "'");
        if (toStdout() || AtomicFile.isStream(path))
            return asked != null ? asked : "png";
        final String name = realName().toLowerCase(Locale.ROOT);
        final String named = name.endsWith(".png") ? "png" : name.endsWith(".pfm") ? "pfm" : null;
        if (named == null && asked == null)
            throw new UsageException("cannot tell which format to write to '" + path
                    + "': name it .png or .pfm, or give --format png or pfm");
        if (named != null && asked != null && !named.equals(asked))
            throw new UsageException("option '--format " + asked + "' contradicts the output name '" + path + "'");
        return asked != null ? asked : named;
    }

    /** The name of the file the output is, links followed (/dev/stdout into a file: that file's name). */
    private String realName() {
        try {
            return (Files.exists(path) ? path.toRealPath() : path).getFileName().toString();
        } catch (final IOException e) {
            return path.getFileName().toString();
        }
    }

    /** Whether the output can be written: through links to their target; a FIFO or device as it is. */
    private void checkWritable() throws UsageException {
        if (AtomicFile.isStream(path)) {
            if (!Files.isWritable(path))
                throw new UsageException("cannot write '" + path + "': permission denied");
            return;
        }
        final Path target;
        try {
            target = Files.exists(path) ? path.toRealPath() : AtomicFile.followLinks(path.toAbsolutePath());
        } catch (final IOException e) {
            throw new UsageException("cannot write '" + path + "': " + e.getMessage());
        }
        if (Files.isDirectory(target))
            throw new UsageException("cannot write '" + path + "': it is a directory");
        if (AtomicFile.isWriteProtected(target))
            throw new UsageException("cannot write '" + path + "': the file is write-protected");
        final Path dir = target.getParent();
        if (!Files.isDirectory(dir))
            throw new UsageException("cannot write '" + path + "': the directory " + dir + " does not exist");
        if (!Files.isWritable(dir))
            throw new UsageException("cannot write '" + path + "': the directory " + dir + " is not writable");
    }
}
