package raytracer.image;

import java.io.DataOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/** Portable float maps: linear RGB floats, the bottom row first, little-endian (scale −1). */
public final class Pfm {

    private Pfm() {
    }

    /** Writes the image (three floats per pixel, top row first); the target is old or complete. */
    public static void writeAtomically(final float[] rgb, final int width, final int height, final Path target)
            throws IOException {
        AtomicFile.write(target, out -> write(rgb, width, height, out));
    }

    /** Encodes the image (three floats per pixel, top row first) as a PFM stream. */
    public static void write(final float[] rgb, final int width, final int height, final OutputStream stream)
            throws IOException {
        if (width <= 0 || height <= 0 || 3L * width * height != rgb.length)
            throw new IllegalArgumentException(
                    "a " + width + "x" + height + " image needs 3 floats per pixel, got " + rgb.length);
        final DataOutputStream out = new DataOutputStream(stream);
        out.write(("PF\n" + width + " " + height + "\n-1.0\n").getBytes(StandardCharsets.US_ASCII));
        for (int y = height - 1; y >= 0; y--)
            for (int i = 3 * y * width; i < 3 * (y + 1) * width; i++)
                out.writeInt(Integer.reverseBytes(Float.floatToIntBits(rgb[i])));
        out.flush();
    }
}
