package raytracer.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The manifest beside the ground truths (manifest.md): for each file, what it shows, how and when it
 * was rendered and at which commit, and the command that renders it again.
 */
final class Manifest {

    private Manifest() {
    }

    static void record(final Path file, final BenchScene scene, final String model, final int width, final int height,
            final int samples, final double seconds) throws IOException {
        final Path manifest = file.toAbsolutePath().getParent().resolve("manifest.md");
        final List<String> lines = Files.exists(manifest) ? new ArrayList<>(Files.readAllLines(manifest))
                : new ArrayList<>(List.of("# Benchmark ground truths", "",
                        "16-bit PNGs rendered by the project itself: each pixel the mean (in double) of N×N samples on the "
                                + "course's grid, through the compiled engine. Rendered again, all of them, with "
                                + "`java -cp target/raytracer.jar raytracer.bench.Bench --regenerate-references`, or one "
                                + "with `--scene NAME` added.",
                        "", "| file | scene | model | size | samples | rendered | commit | seconds |",
                        "| --- | --- | --- | --- | --- | --- | --- | --- |"));
        final String name = file.getFileName().toString();
        lines.removeIf(l -> l.startsWith("| " + name + " |"));
        lines.add(String.format(Locale.ROOT, "| %s | %s | %s | %dx%d | %dx%d | %s | %s | %.1f |", name, scene.id, model,
                width, height, samples, samples, Instant.now().toString().substring(0, 19) + "Z", commit(), seconds));
        Files.write(manifest, lines);
    }

    private static String commit() {
        try {
            final Process p = new ProcessBuilder("git", "rev-parse", "--short", "HEAD").redirectErrorStream(true).start();
            final String out = new String(p.getInputStream().readAllBytes()).strip();
            return p.waitFor() == 0 ? out : "unknown";
        } catch (final IOException e) {
            return "unknown";
        } catch (final InterruptedException e) {
            Thread.currentThread().interrupt();
            return "unknown";
        }
    }
}
