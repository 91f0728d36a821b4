package raytracer.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFileTest {

    @TempDir
    Path dir;

    @Test
    void write_newFile_isAnOrdinaryReadableFile() throws Exception {
        final Path target = dir.resolve("new.txt");

        AtomicFile.write(target, f -> Files.writeString(f, "content"));

        assertEquals("content", Files.readString(target));
        assertEquals("rw-r--r--", PosixFilePermissions.toString(Files.getPosixFilePermissions(target)));
    }

    @Test
    void write_existingFile_keepsItsPermissions() throws Exception {
        final Path target = dir.resolve("old.txt");
        Files.writeString(target, "old");
        Files.setPosixFilePermissions(target, PosixFilePermissions.fromString("rw-rw----"));

        AtomicFile.write(target, f -> Files.writeString(f, "new"));

        assertEquals("new", Files.readString(target));
        assertEquals("rw-rw----", PosixFilePermissions.toString(Files.getPosixFilePermissions(target)));
    }

    @Test
    void write_failingContent_leavesTheTargetAndNoTemporaryFile() throws Exception {
        final Path target = dir.resolve("kept.txt");
        Files.writeString(target, "kept");

        assertThrows(IOException.class, () -> AtomicFile.write(target, f -> {
            Files.writeString(f, "half");
            throw new IOException("disk full");
        }));

        assertEquals("kept", Files.readString(target));
        try (var files = Files.list(dir)) {
            assertEquals(List.of(target), files.toList());
        }
    }
}
