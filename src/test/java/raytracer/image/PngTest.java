package raytracer.image;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayOutputStream;
import java.nio.file.Path;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("project")
class PngTest {

    @TempDir
    Path dir;

    @Test
    void writeAtomically_randomPixels_readBackEqual() throws Exception {
        final SplittableRandom random = new SplittableRandom(7);
        final int[] pixels = new int[37 * 23];
        for (int i = 0; i < pixels.length; i++)
            pixels[i] = random.nextInt(1 << 24);
        final Path file = dir.resolve("random.png");

        Png.writeAtomically(pixels, 37, 23, file);

        final int[] size = new int[2];
        assertArrayEquals(pixels, Png.read(file, size));
        assertArrayEquals(new int[] { 37, 23 }, size);
    }

    @Test
    void write_sizeNotMatchingThePixels_isRejected() {
        assertThrows(IllegalArgumentException.class, () -> Png.write(new int[10], 3, 3, new ByteArrayOutputStream()));
    }
}
