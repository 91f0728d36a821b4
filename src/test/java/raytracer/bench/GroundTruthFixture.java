package raytracer.bench;

import java.nio.file.Files;
import java.nio.file.Path;

/** Ground truths from given pixel values, written to a 16-bit PNG and read back like the stored ones. */
final class GroundTruthFixture {

    private GroundTruthFixture() {
    }

    static GroundTruth of(final int width, final int height, final float[] rgb) {
        try {
            final Path file = Files.createTempFile("truth", ".png");
            try {
                new GroundTruth(width, height, rgb).write(file);
                return GroundTruth.read(file);
            } finally {
                Files.deleteIfExists(file);
            }
        } catch (final java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
