package raytracer.image;

import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Iterator;

import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;

/**
 * An image to texture surfaces with: its texels row by row from the top, each 0xRRGGBB with 8 bits
 * per channel (an alpha channel is dropped). Read through ImageIO (PNG and JPEG, and whatever else
 * it reads). The texels are not copied: they must not be changed.
 *
 * @param name how messages and reports name the image (its file name)
 */
public record TextureImage(String name, int width, int height, int[] texels) {

    /** The most texels an image may have (those of an 8192 × 8192 image), so that a texture cannot exhaust memory. */
    public static final long MAX_TEXELS = 1L << 26;

    public TextureImage {
        if (width <= 0 || height <= 0 || (long) width * height != texels.length)
            throw new IllegalArgumentException("a " + width + "x" + height + " image needs as many texels, got "
                    + texels.length);
    }

    /**
     * Reads the image file.
     *
     * @throws NoSuchFileException if it does not exist
     * @throws IOException         if it is no image ImageIO can read, or too large
     */
    public static TextureImage read(final Path file, final String name) throws IOException {
        if (!Files.exists(file))
            throw new NoSuchFileException(file.toString());
        try (ImageInputStream in = ImageIO.createImageInputStream(file.toFile())) {
            final Iterator<ImageReader> readers = in == null ? null : ImageIO.getImageReaders(in);
            if (readers == null || !readers.hasNext())
                throw new IOException("is not an image that can be read (PNG or JPEG)");
            final ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, true);
                // The size first, from the header: a huge image is refused before it is decoded.
                final long texels = (long) reader.getWidth(0) * reader.getHeight(0);
                if (texels > MAX_TEXELS)
                    throw new IOException("is " + reader.getWidth(0) + "x" + reader.getHeight(0) + ", more texels than a "
                            + "texture may have (8192x8192)");
                return of(name, reader.read(0));
            } finally {
                reader.dispose();
            }
        }
    }

    /**
     * The image's texels. A grey image's samples are taken as they are: the conversion to RGB that
     * {@code getRGB} makes treats them as linear and brightens them.
     */
    static TextureImage of(final String name, final BufferedImage image) {
        final int w = image.getWidth(), h = image.getHeight();
        final int[] texels = new int[w * h];
        if (image.getColorModel().getColorSpace().getType() == ColorSpace.TYPE_GRAY) {
            final Raster raster = image.getRaster();
            final int max = (1 << image.getColorModel().getComponentSize(0)) - 1;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    final int g = (int) Math.round(255.0 * raster.getSample(x, y, 0) / max);
                    texels[y * w + x] = g << 16 | g << 8 | g;
                }
        } else {
            image.getRGB(0, 0, w, h, texels, 0, w);
            for (int i = 0; i < texels.length; i++)
                texels[i] &= 0xFFFFFF;
        }
        return new TextureImage(name, w, h, texels);
    }

    @Override
    public String toString() {
        return name + " (" + width + "x" + height + ")";
    }
}
