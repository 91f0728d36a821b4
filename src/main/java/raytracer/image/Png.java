package raytracer.image;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;

import javax.imageio.ImageIO;

/** Reading and writing 8-bit RGB PNG images as 0xRRGGBB pixel arrays. */
public final class Png {

    private Png() {
    }

    /** Writes the image as PNG; the target is either its old self or the complete new image. */
    public static void writeAtomically(final int[] rgb, final int width, final int height, final Path target)
            throws IOException {
        AtomicFile.write(target, out -> write(rgb, width, height, out));
    }

    /** {@link #writeAtomically(int[], int, int, Path)} for a picture drawn with Java2D. */
    public static void writeAtomically(final BufferedImage image, final Path target) throws IOException {
        final int w = image.getWidth(), h = image.getHeight();
        final int[] rgb = image.getRGB(0, 0, w, h, null, 0, w);
        for (int i = 0; i < rgb.length; i++)
            rgb[i] &= 0xFFFFFF;
        writeAtomically(rgb, w, h, target);
    }

    private static final byte[] SIGNATURE = { (byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
    /** PNG's row filter that stores each byte as its difference to the byte above. */
    private static final int FILTER_UP = 2;

    /**
     * Encodes 8-bit RGB pixels (0xRRGGBB, row-major) as a PNG stream. Written here rather than
     * through ImageIO, whose first use in a process (its plugin registry, its adaptive filters run
     * by the interpreter) takes longer than rendering a small scene.
     */
    public static void write(final int[] rgb, final int width, final int height, final OutputStream out)
            throws IOException {
        if (width <= 0 || height <= 0 || (long) width * height != rgb.length)
            throw new IllegalArgumentException(
                    "a " + width + "x" + height + " image needs as many pixels, got " + rgb.length);
        out.write(SIGNATURE);
        final ByteBuffer header = ByteBuffer.allocate(13).putInt(width).putInt(height).put((byte) 8).put((byte) 2)
                .put((byte) 0).put((byte) 0).put((byte) 0);
        chunk(out, "IHDR", header.array(), 13);
        final Deflater deflater = new Deflater(Deflater.DEFAULT_COMPRESSION);
        try {
            final ByteArrayOutputStream compressed = new ByteArrayOutputStream();
            try (DeflaterOutputStream z = new DeflaterOutputStream(compressed, deflater, 1 << 16)) {
                final byte[] row = new byte[1 + 3 * width];
                row[0] = FILTER_UP;
                for (int y = 0; y < height; y++) {
                    for (int x = 0, k = 1, i = y * width; x < width; x++, i++) {
                        final int p = rgb[i], above = y == 0 ? 0 : rgb[i - width];
                        row[k++] = (byte) ((p >> 16) - (above >> 16));
                        row[k++] = (byte) ((p >> 8) - (above >> 8));
                        row[k++] = (byte) (p - above);
                    }
                    z.write(row);
                }
            }
            chunk(out, "IDAT", compressed.toByteArray(), compressed.size());
        } finally {
            deflater.end();
        }
        chunk(out, "IEND", new byte[0], 0);
    }

    private static void chunk(final OutputStream out, final String type, final byte[] data, final int length)
            throws IOException {
        final byte[] name = type.getBytes(StandardCharsets.US_ASCII);
        final CRC32 crc = new CRC32();
        crc.update(name);
        crc.update(data, 0, length);
        out.write(ByteBuffer.allocate(4).putInt(length).array());
        out.write(name);
        out.write(data, 0, length);
        out.write(ByteBuffer.allocate(4).putInt((int) crc.getValue()).array());
    }

    /** The pixels of a PNG file as 0xRRGGBB, row-major. */
    public static int[] read(final Path file, final int[] sizeOut) throws IOException {
        final BufferedImage img = ImageIO.read(file.toFile());
        if (img == null)
            throw new IOException(file + " is not an image ImageIO can read");
        sizeOut[0] = img.getWidth();
        sizeOut[1] = img.getHeight();
        final int[] rgb = img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
        for (int i = 0; i < rgb.length; i++)
            rgb[i] &= 0xFFFFFF;
        return rgb;
    }
}
