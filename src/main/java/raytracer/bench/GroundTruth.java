package raytracer.bench;

import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ColorModel;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.Raster;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Supplier;

import javax.imageio.ImageIO;

import raytracer.core.SampleGrid;
import raytracer.core.Scene;
import raytracer.compile.Sampler;
import raytracer.image.AtomicFile;

/**
 * A scene's ground truth: the mean of s × s samples per pixel on the course's grid, kept in double
 * and stored as a 16-bit PNG (so its rounding, 1/65535, is far below what it measures).
 */
final class GroundTruth {

    private final int width, height;
    /** Linear RGB in [0, 1], three values per pixel. */
    private final float[] rgb;

    GroundTruth(final int width, final int height, final float[] rgb) {
        this.width = width;
        this.height = height;
        this.rgb = rgb;
    }

    /** Renders the ground truth with s × s samples per pixel on all cores, through the compiled scene. */
    static GroundTruth render(final Scene scene, final int width, final int height, final int s, final int threads) {
        final Supplier<Sampler> samplers = Sampler.compiled(scene);
        final float[] rgb = new float[3 * width * height];
        final AtomicInteger nextRow = new AtomicInteger();
        final Runnable worker = () -> {
            final Sampler sampler = samplers.get();
            final float[] c = new float[3];
            for (int y = nextRow.getAndIncrement(); y < height; y = nextRow.getAndIncrement()) {
                final SampleGrid grid = new SampleGrid(width, height, s, 0, y);
                for (int x = 0; x < width; x++, grid.nextPixel()) {
                    double r = 0, g = 0, b = 0;
                    for (int j = 0; j < s; j++)
                        for (int i = 0; i < s; i++) {
                            sampler.sample(grid.x(i), grid.y(j), c, 0);
                            r += c[0];
                            g += c[1];
                            b += c[2];
                        }
                    final int k = 3 * (y * width + x);
                    rgb[k] = (float) (r / (s * s));
                    rgb[k + 1] = (float) (g / (s * s));
                    rgb[k + 2] = (float) (b / (s * s));
                }
            }
        };
        final Thread[] pool = new Thread[threads];
        for (int i = 0; i < threads; i++)
            (pool[i] = new Thread(worker, "ground-truth-" + i)).start();
        try {
            for (final Thread t : pool)
                t.join();
        } catch (final InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while rendering a ground truth", e);
        }
        return new GroundTruth(width, height, rgb);
    }

    int width() {
        return width;
    }

    int height() {
        return height;
    }

    /** Channel c (0 red, 1 green, 2 blue) of pixel i, on the 0–255 scale. */
    double level(final int pixel, final int channel) {
        return 255.0 * rgb[3 * pixel + channel];
    }

    void write(final Path file) throws IOException {
        final ColorModel model = new ComponentColorModel(ColorSpace.getInstance(ColorSpace.CS_sRGB), false, false,
                Transparency.OPAQUE, DataBuffer.TYPE_USHORT);
        final WritableRaster raster = Raster.createInterleavedRaster(DataBuffer.TYPE_USHORT, width, height, 3, null);
        final int[] pixel = new int[3];
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++) {
                for (int c = 0; c < 3; c++)
                    pixel[c] = Math.min(65535, Math.max(0, Math.round(65535 * rgb[3 * (y * width + x) + c])));
                raster.setPixel(x, y, pixel);
            }
        Files.createDirectories(file.toAbsolutePath().getParent());
        AtomicFile.write(file, out -> {
            if (!ImageIO.write(new BufferedImage(model, raster, false, null), "png", out))
                throw new IOException("no 16-bit PNG writer is available");
        });
    }

    static GroundTruth read(final Path file) throws IOException {
        final BufferedImage img = ImageIO.read(file.toFile());
        if (img == null || img.getRaster().getNumBands() < 3)
            throw new IOException(file + " is not an RGB image");
        final int w = img.getWidth(), h = img.getHeight();
        final boolean sixteen = img.getRaster().getTransferType() == DataBuffer.TYPE_USHORT;
        final float[] rgb = new float[3 * w * h];
        final int[] pixel = new int[img.getRaster().getNumBands()];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                img.getRaster().getPixel(x, y, pixel);
                for (int c = 0; c < 3; c++)
                    rgb[3 * (y * w + x) + c] = pixel[c] / (sixteen ? 65535f : 255f);
            }
        return new GroundTruth(w, h, rgb);
    }
}
