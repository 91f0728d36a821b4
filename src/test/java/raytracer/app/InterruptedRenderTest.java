package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A render stopped from outside (as by Ctrl-C or kill) leaves the previous picture and no debris. */
@Tag("project")
class InterruptedRenderTest {

    /** A render of the course scene into png, stopped from outside once its progress bar shows; what it printed after that. */
    private static String stoppedWhileRendering(final Path png) throws Exception {
        final String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        final Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), "raytracer.core.def.Main",
                "--engine", "course", "-s", "8", "--progress", "-o", png.toString()).redirectErrorStream(true).start();

        // The progress bar's first line says a tile is done: the render is under way, the picture not yet written.
        final BufferedReader out = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8));
        for (int c = out.read(); c != -1 && c != '['; c = out.read())
            continue;
        assertTrue(p.isAlive(), "the render ended before it could be interrupted");
        // Through the handle, which only signals: Process.destroy would also close the output before it is read.
        p.toHandle().destroy();
        assertTrue(p.waitFor(20, TimeUnit.SECONDS));
        final StringBuilder rest = new StringBuilder("[");
        for (int c = out.read(); c != -1; c = out.read())
            rest.append((char) c);
        return rest.toString();
    }

    @Test
    void main_terminatedWhileRendering_keepsThePreviousOutput(@TempDir final Path dir) throws Exception {
        final Path png = dir.resolve("picture.png");
        Files.writeString(png, "the previous picture");

        stoppedWhileRendering(png);

        assertEquals("the previous picture", Files.readString(png));
        try (var files = Files.list(dir)) {
            assertEquals(List.of(png), files.toList());
        }
    }

    @Test
    void main_terminatedWhileRendering_endsTheProgressLineAndSaysInterrupted(@TempDir final Path dir) throws Exception {
        final String printed = stoppedWhileRendering(dir.resolve("picture.png"));

        assertTrue(printed.endsWith(" left \nraytracer: interrupted\n"), printed);
    }
}
