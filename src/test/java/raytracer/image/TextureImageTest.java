package raytracer.image;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("project")
class TextureImageTest {

    @TempDir
    Path dir;

    @Test
    void read_png_givesItsTexelsRowByRowFromTheTop() throws IOException {
        final Path png = dir.resolve("t.png");
        Png.writeAtomically(new int[] { 0xFF0000, 0x00FF00, 0x0000FF, 0x123456, 0xABCDEF, 0x000000 }, 3, 2, png);

        final TextureImage t = TextureImage.read(png, "t.png");

        assertEquals(3, t.width());
        assertEquals(2, t.height());
        assertArrayEquals(new int[] { 0xFF0000, 0x00FF00, 0x0000FF, 0x123456, 0xABCDEF, 0x000000 }, t.texels());
    }

    @Test
    void read_greyPng_keepsItsLevels() throws IOException {
        final BufferedImage grey = new BufferedImage(2, 1, BufferedImage.TYPE_BYTE_GRAY);
        grey.getRaster().setSample(0, 0, 0, 64);
        grey.getRaster().setSample(1, 0, 0, 200);
        final Path png = dir.resolve("grey.png");
        ImageIO.write(grey, "png", png.toFile());

        assertArrayEquals(new int[] { 0x404040, 0xC8C8C8 }, TextureImage.read(png, "grey.png").texels());
    }

    @Test
    void read_jpeg_isRead() throws IOException {
        final BufferedImage rgb = new BufferedImage(4, 4, BufferedImage.TYPE_INT_RGB);
        final Path jpg = dir.resolve("t.jpg");
        ImageIO.write(rgb, "jpeg", jpg.toFile());

        assertEquals(16, TextureImage.read(jpg, "t.jpg").texels().length);
    }

    @Test
    void read_notAnImage_saysSo() throws IOException {
        final Path text = Files.writeString(dir.resolve("t.png"), "not a picture");

        final IOException e = assertThrows(IOException.class, () -> TextureImage.read(text, "t.png"));

        assertTrue(e.getMessage().startsWith("is not an image"), e.getMessage());
    }

    @Test
    void read_missing_isNoSuchFile() {
        assertThrows(NoSuchFileException.class, () -> TextureImage.read(dir.resolve("none.png"), "none.png"));
    }
}
