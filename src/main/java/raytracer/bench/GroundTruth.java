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

import raytracer.compile.Tracer;
import raytracer.core.Scene;
import raytracer.image.AtomicFile;
import raytracer.pixels.Sampling;
import raytracer.sampling.SamplePattern;
import raytracer.sampling.SamplePositions;

/**
 * A scene's ground truth: per pixel the mean, kept in double, of two independent stratified-jitter
 * renders of s × s samples each (seeds no measured configuration uses), box-filtered over the
 * course's pixel; stored as a 16-bit PNG (its rounding, 1/65535, is far below what it measures).
 * The two halves also estimate its own error: the mean of two independent estimates is off by
 * about half the RMS of their difference.
 */
final class GroundTruth {

    /** The seeds of the two halves; the benchmark's configurations use {@link Sampling#DEFAULT_SEED}. */
    static final long SEED_A = 0x5EED_0A, SEED_B = 0x5EED_0B;

    private final int width, height;
    /** Linear RGB in [0, 1], three values per pixel. */
    private final float[] rgb;
    /** The estimated RMSE of this truth itself, on the 0–255 scale; NaN when not known (read from a file). */
    private final double ownError;

    GroundTruth(final int width, final int height, final float[] rgb) {
        this(width, height, rgb, Double.NaN);
    }

    private GroundTruth(final int width, final int height, final float[] rgb, final double ownError) {
        this.width = width;
        this.height = height;
        this.rgb = rgb;
        this.ownError = ownError;
    }

    /** Renders the ground truth, two halves of s × s samples per pixel, on all cores, through the compiled scene. */
    static GroundTruth render(final Scene scene, final int width, final int height, final int s, final int threads) {
        final double[] a = half(scene, width, height, s, threads, SEED_A), b = half(scene, width, height, s, threads, SEED_B);
        final float[] rgb = new float[a.length];
        double squares = 0;
        for (int i = 0; i < a.length; i++) {
            rgb[i] = (float) ((a[i] + b[i]) / 2);
            squares += square(255 * (a[i] - b[i]));
        }
        return new GroundTruth(width, height, rgb, Math.sqrt(squares / a.length) / 2);
    }

    private static double square(final double x) {
        return x * x;
    }

    /** The mean of s × s jittered samples per pixel, in double. */
    private static double[] half(final Scene scene, final int width, final int height, final int s, final int threads,
            final long seed) {
        final Supplier<Tracer> tracers = Tracer.compiled(scene);
        final double[] rgb = new double[3 * width * height];
        final AtomicInteger nextRow = new AtomicInteger();
        final Runnable worker = () -> {
            final Tracer tracer = tracers.get();
            final float[] c = new float[3];
            for (int y = nextRow.getAndIncrement(); y < height; y = nextRow.getAndIncrement()) {
                final SamplePositions positions = new SamplePositions(SamplePattern.JITTER, seed, width, height, s, 0, y,
                        false);
                for (int x = 0; x < width; x++, positions.nextPixel()) {
                    double r = 0, g = 0, b = 0;
                    for (int k = 0; k < positions.count(); k++) {
                        tracer.sample(positions.x(k), positions.y(k), c, 0);
                        r += c[0];
                        g += c[1];
                        b += c[2];
                    }
                    final int i = 3 * (y * width + x);
                    rgb[i] = r / positions.count();
                    rgb[i + 1] = g / positions.count();
                    rgb[i + 2] = b / positions.count();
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
        return rgb;
    }

    /** The estimated RMSE of this truth itself (0–255 scale), NaN for one read from a file. */
    double ownError() {
        return ownError;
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
