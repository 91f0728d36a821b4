package raytracer.image;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;

import javax.imageio.ImageIO;

/** Reading and writing 8-bit RGB PNG images as 0xRRGGBB pixel arrays. */
public final class Png {

    private Png() {
    }

    public static BufferedImage toImage(final int[] rgb, final int width, final int height) {
        final BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        img.setRGB(0, 0, width, height, rgb, 0, width);
        return img;
    }

    /** Writes the image as PNG; the target is either its old self or the complete new image. */
    public static void writeAtomically(final int[] rgb, final int width, final int height, final Path target)
            throws IOException {
        AtomicFile.write(target, file -> {
            if (!ImageIO.write(toImage(rgb, width, height), "png", file.toFile()))
                throw new IOException("no PNG writer is available");
        });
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
