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
            final int samples, final double ownError, final double seconds) throws IOException {
        final Path manifest = file.toAbsolutePath().getParent().resolve("manifest.md");
        final List<String> lines = Files.exists(manifest) ? new ArrayList<>(Files.readAllLines(manifest))
                : new ArrayList<>(List.of("# Benchmark ground truths", "",
                        "16-bit PNGs rendered by the project itself, through the compiled engine: each pixel the mean "
                                + "(in double) of two independent halves of N×N stratified-jitter samples over the "
                                + "course's pixel, with seeds no measured configuration uses. 'own RMSE' estimates the "
                                + "truth's own error (0–255 scale) as half the RMS difference of the halves. Rendered "
                                + "again, all of them, with `java -cp target/raytracer.jar raytracer.bench.Bench "
                                + "--regenerate-references`, or one with `--scene NAME` added.",
                        "", "| file | scene | model | size | samples | own RMSE | rendered | commit | seconds |",
                        "| --- | --- | --- | --- | --- | ---: | --- | --- | ---: |"));
        final String name = file.getFileName().toString();
        lines.removeIf(l -> l.startsWith("| " + name + " |"));
        lines.add(String.format(Locale.ROOT, "| %s | %s | %s | %dx%d | 2 × %dx%d | %.4f | %s | %s | %.1f |", name, scene.id,
                model, width, height, samples, samples, ownError, Instant.now().toString().substring(0, 19) + "Z", commit(),
                seconds));
        Files.write(manifest, lines);
    }

    /** The own RMSE the manifest beside file gives it, NaN where it has none. */
    static double ownError(final Path file) throws IOException {
        final Path manifest = file.toAbsolutePath().getParent().resolve("manifest.md");
        if (!Files.exists(manifest))
            return Double.NaN;
        final String name = file.getFileName().toString();
        for (final String line : Files.readAllLines(manifest))
            if (line.startsWith("| " + name + " |")) {
                final String[] cells = line.split("\\|");
                try {
                    return Double.parseDouble(cells[6].strip());
                } catch (final NumberFormatException | ArrayIndexOutOfBoundsException e) {
                    return Double.NaN;
                }
            }
        return Double.NaN;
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
