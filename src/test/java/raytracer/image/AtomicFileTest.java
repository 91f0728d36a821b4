package raytracer.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.concurrent.CompletableFuture;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("project")
class AtomicFileTest {

    @TempDir
    Path dir;

    private static AtomicFile.Content text(final String s) {
        return out -> out.write(s.getBytes(StandardCharsets.UTF_8));
    }

    @Test
    void write_newFile_hasThePermissionsTheUmaskGives() throws Exception {
        final Path target = dir.resolve("new.txt"), plain = Files.createFile(dir.resolve("plain.txt"));

        AtomicFile.write(target, text("content"));

        assertEquals("content", Files.readString(target));
        assertEquals(Files.getPosixFilePermissions(plain), Files.getPosixFilePermissions(target));
    }

    @Test
    void write_existingFile_keepsItsPermissions() throws Exception {
        final Path target = dir.resolve("old.txt");
        Files.writeString(target, "old");
        Files.setPosixFilePermissions(target, PosixFilePermissions.fromString("rw-rw----"));

        AtomicFile.write(target, text("new"));

        assertEquals("new", Files.readString(target));
        assertEquals("rw-rw----", PosixFilePermissions.toString(Files.getPosixFilePermissions(target)));
    }

    @Test
    void write_failingContent_leavesTheTargetAndNoTemporaryFile() throws Exception {
        final Path target = dir.resolve("kept.txt");
        Files.writeString(target, "kept");

        assertThrows(IOException.class, () -> AtomicFile.write(target, out -> {
            out.write("half".getBytes(StandardCharsets.UTF_8));
            throw new IOException("disk full");
        }));

        assertEquals("kept", Files.readString(target));
        try (var files = Files.list(dir)) {
            assertEquals(List.of(target), files.toList());
        }
    }

    @Test
    void write_throughASymbolicLink_writesItsTargetAndKeepsTheLink() throws Exception {
        final Path real = dir.resolve("real.txt"), link = Files.createSymbolicLink(dir.resolve("link.txt"), real.getFileName());

        AtomicFile.write(link, text("through the link"));

        assertTrue(Files.isSymbolicLink(link));
        assertEquals("through the link", Files.readString(real));
    }

    @Test
    void write_intoAFifo_writesIntoItAndKeepsIt() throws Exception {
        final Path fifo = dir.resolve("fifo");
        assumeTrue(new ProcessBuilder("mkfifo", fifo.toString()).start().waitFor() == 0,
                () -> AtomicFileTest.class.getSimpleName() + ": mkfifo is not available, so FIFOs are not tried");
        final CompletableFuture<String> read = CompletableFuture.supplyAsync(() -> {
            try {
                return Files.readString(fifo);
            } catch (final IOException e) {
                throw new IllegalStateException(e);
            }
        });

        AtomicFile.write(fifo, text("into the pipe"));

        assertEquals("into the pipe", read.get());
        assertTrue(!Files.isRegularFile(fifo) && Files.exists(fifo), "still a FIFO");
    }

    @Test
    void write_throughALinkToAFifo_writesIntoThePipe() throws Exception {
        // As /dev/stdout is: a link to a descriptor that is a pipe.
        final Path fifo = dir.resolve("pipe");
        assumeTrue(new ProcessBuilder("mkfifo", fifo.toString()).start().waitFor() == 0,
                () -> AtomicFileTest.class.getSimpleName() + ": mkfifo is not available, so FIFOs are not tried");
        final Path link = Files.createSymbolicLink(dir.resolve("out"), fifo);
        final CompletableFuture<String> read = CompletableFuture.supplyAsync(() -> {
            try {
                return Files.readString(fifo);
            } catch (final IOException e) {
                throw new IllegalStateException(e);
            }
        });

        AtomicFile.write(link, text("down the pipe"));

        assertEquals("down the pipe", read.get());
        assertTrue(Files.isSymbolicLink(link) && !Files.isRegularFile(fifo) && Files.exists(fifo));
    }
}
