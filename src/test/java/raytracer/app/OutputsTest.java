package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Arrays;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Where the picture goes and in which format: as the output's name says, or --format, or standard output. */
@Tag("project")
class OutputsTest {

    private static final byte[] PNG_SIGNATURE = { (byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };

    @TempDir
    Path dir;

    private final ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();

    private int run(final String... args) {
        final String[] all = Arrays.copyOf(args, args.length + 5);
        System.arraycopy(new String[] { "--width", "16", "--height", "12", "--quiet" }, 0, all, args.length, 5);
        return Cli.run(all, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private String errors() {
        return err.toString(StandardCharsets.UTF_8);
    }

    @Test
    void render_pfmName_writesPfm() throws Exception {
        final Path pfm = dir.resolve("linear.PFM");

        assertEquals(RenderCommand.OK, run("-o", pfm.toString()), errors());

        assertArrayEquals("PF\n16 12\n".getBytes(StandardCharsets.US_ASCII), Arrays.copyOf(Files.readAllBytes(pfm), 9));
    }

    @Test
    void render_unknownExtension_exitsTwoNamingTheFormats() {
        final Path jpg = dir.resolve("x.jpg");

        assertEquals(RenderCommand.USAGE, run("-o", jpg.toString()));

        assertTrue(errors().contains(".png or .pfm"), errors());
        assertFalse(Files.exists(jpg));
    }

    @Test
    void render_unknownExtensionWithFormat_writesThatFormat() throws Exception {
        final Path file = dir.resolve("picture");

        assertEquals(RenderCommand.OK, run("-o", file.toString(), "--format", "PNG"), errors());

        assertArrayEquals(PNG_SIGNATURE, Arrays.copyOf(Files.readAllBytes(file), 8));
    }

    @Test
    void render_formatContradictingTheName_exitsTwo() {
        final Path png = dir.resolve("x.png");

        assertEquals(RenderCommand.USAGE, run("-o", png.toString(), "--format", "pfm"));

        assertTrue(errors().contains("contradicts"), errors());
        assertFalse(Files.exists(png));
    }

    @Test
    void render_dashOutput_writesPngToStandardOutputAndTheReportToStandardError() {
        assertEquals(RenderCommand.OK, Cli.run(new String[] { "--width", "16", "--height", "12", "-o", "-" },
                new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8)));

        assertArrayEquals(PNG_SIGNATURE, Arrays.copyOf(out.toByteArray(), 8));
        assertTrue(errors().contains("rendered standard output"), errors());
    }

    @Test
    void render_throughASymbolicLink_writesItsTargetAndKeepsTheLink() throws Exception {
        final Path real = dir.resolve("real.png");
        final Path link = Files.createSymbolicLink(dir.resolve("link.png"), real.getFileName());

        assertEquals(RenderCommand.OK, run("-o", link.toString()), errors());

        assertTrue(Files.isSymbolicLink(link));
        assertArrayEquals(PNG_SIGNATURE, Arrays.copyOf(Files.readAllBytes(real), 8));
    }

    @Test
    void render_writeProtectedOutput_exitsTwoAndLeavesIt() throws Exception {
        final Path png = dir.resolve("kept.png");
        Files.writeString(png, "the previous picture");
        Files.setPosixFilePermissions(png, PosixFilePermissions.fromString("r--r--r--"));

        assertEquals(RenderCommand.USAGE, run("-o", png.toString()));

        assertTrue(errors().contains("cannot write '" + png + "': the file is write-protected"), errors());
        assertEquals("the previous picture", Files.readString(png));
    }

    @Test
    void render_writeProtectedThroughALink_exitsTwoAndLeavesTheTarget() throws Exception {
        final Path real = dir.resolve("real.png");
        Files.writeString(real, "the previous picture");
        Files.setPosixFilePermissions(real, PosixFilePermissions.fromString("r--r--r--"));
        final Path link = Files.createSymbolicLink(dir.resolve("link.png"), real.getFileName());

        assertEquals(RenderCommand.USAGE, run("-o", link.toString()));

        assertEquals("the previous picture", Files.readString(real));
    }
}
