package raytracer.image;

import java.io.BufferedOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/** Portable float maps: linear RGB floats, the bottom row first, little-endian (scale −1). */
public final class Pfm {

    private Pfm() {
    }

    /** Writes the image (three floats per pixel, top row first) beside the target, then moves it in place. */
    public static void writeAtomically(final float[] rgb, final int width, final int height, final Path target)
            throws IOException {
        final Path absolute = target.toAbsolutePath();
        final Path temp = Files.createTempFile(absolute.getParent(), "." + absolute.getFileName(), ".tmp");
        temp.toFile().deleteOnExit();
        try {
            try (OutputStream file = Files.newOutputStream(temp);
                    DataOutputStream out = new DataOutputStream(new BufferedOutputStream(file, 1 << 16))) {
                out.write(("PF\n" + width + " " + height + "\n-1.0\n").getBytes(StandardCharsets.US_ASCII));
                for (int y = height - 1; y >= 0; y--)
                    for (int i = 3 * y * width; i < 3 * (y + 1) * width; i++)
                        out.writeInt(Integer.reverseBytes(Float.floatToIntBits(rgb[i])));
            }
            Files.move(temp, absolute, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } finally {
            Files.deleteIfExists(temp);
        }
    }
}
