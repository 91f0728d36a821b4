package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("project")
class SafeUnzipTest {

    @TempDir
    Path dir;

    private Path zip(final String... namesAndTexts) throws IOException {
        final Path zip = dir.resolve("s" + System.nanoTime() + ".zip");
        try (OutputStream file = Files.newOutputStream(zip); ZipOutputStream out = new ZipOutputStream(file)) {
            for (int i = 0; i < namesAndTexts.length; i += 2) {
                out.putNextEntry(new ZipEntry(namesAndTexts[i]));
                out.write(namesAndTexts[i + 1].getBytes(StandardCharsets.UTF_8));
                out.closeEntry();
            }
        }
        return zip;
    }

    @Test
    void unpack_plainZip_writesItsFilesInside() throws Exception {
        final Path into = Files.createDirectories(dir.resolve("into"));

        SafeUnzip.unpack(zip("a/b.txt", "hello", "c.txt", "world"), into);

        assertEquals("hello", Files.readString(into.resolve("a/b.txt")));
        assertEquals("world", Files.readString(into.resolve("c.txt")));
    }

    @Test
    void unpack_entryLeadingOutside_isRefusedAndWritesNothingThere() throws Exception {
        final Path into = Files.createDirectories(dir.resolve("into"));

        final SafeUnzip.Refused e = assertThrows(SafeUnzip.Refused.class,
                () -> SafeUnzip.unpack(zip("../escaped.txt", "x"), into));

        assertEquals("the entry '../escaped.txt' leads outside the folder it is unpacked into", e.getMessage());
        assertFalse(Files.exists(dir.resolve("escaped.txt")));
    }

    @Test
    void unpack_absoluteEntry_isRefused() throws Exception {
        assertThrows(SafeUnzip.Refused.class,
                () -> SafeUnzip.unpack(zip("/tmp/escaped.txt", "x"), Files.createDirectories(dir.resolve("into"))));
    }

    @Test
    void unpack_moreEntriesThanTheLimit_isRefused() throws Exception {
        final SafeUnzip.Refused e = assertThrows(SafeUnzip.Refused.class, () -> SafeUnzip.unpack(
                zip("a", "1", "b", "2", "c", "3"), Files.createDirectories(dir.resolve("into")), 2, 1000));

        assertEquals("more than 2 entries", e.getMessage());
    }

    @Test
    void unpack_moreBytesThanTheLimit_isRefusedAsTheyAreWritten() throws Exception {
        final SafeUnzip.Refused e = assertThrows(SafeUnzip.Refused.class, () -> SafeUnzip.unpack(
                zip("big", "x".repeat(5000)), Files.createDirectories(dir.resolve("into")), 10, 4096));

        assertEquals("more than 4,096 bytes unpacked", e.getMessage());
    }
}
