package raytracer.bench;

import java.io.File;
import java.io.IOException;
import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

import raytracer.obj.ObjWriter;
import raytracer.provenance.Release;
import raytracer.scene.Models;

/**
 * What a user of the command line waits for: whole renders, each in a fresh JVM (start-up, class
 * loading, reading, building, the cold render and writing the picture), timed from process start
 * to exit.
 */
record ProcessTimes(List<Row> rows) {

    /** One command line, its runs' best and median wall time, or why it failed. */
    record Row(String what, String arguments, int runs, double bestS, double medianS, String failure) {
    }

    private static final Path BUNNY = Path.of("../shared/data/bunny.obj");

    static ProcessTimes measure(final Path dir, final boolean quick) throws IOException, InterruptedException {
        final List<Row> rows = new ArrayList<>();
        final int runs = quick ? 1 : 5;
        final Path out = dir.resolve("process.png");
        final List<String> small = quick ? List.of("--width", "160", "--height", "120") : List.of();
        rows.add(time("course scene, bundled model", args(small), out, runs));
        rows.add(time("course scene, bundled model, --engine course", args(small, "--engine", "course"), out, runs));
        if (!quick && Files.isReadable(BUNNY))
            rows.add(time("course scene, the course's bunny", args(small, "--model", BUNNY.toString()), out, runs));
        if (!quick)
            rows.add(time("course scene, 1920×1080, the README's final setting", args(small, "--width", "1920",
                    "--height", "1080", "--sampler", "sobol", "-s", "8", "--max-error", "16"), out, runs));
        if (!quick) {
            final Path big = dir.resolve("million.obj");
            try (Writer w = Files.newBufferedWriter(big)) {
                ObjWriter.write(Models.bumpyBall(708, 708), "raytracer bench: the bumpy ball of bigmesh", w);
            }
            try {
                rows.add(time("course scene, a 1,001,112-triangle model at 1 spp",
                        args(small, "--model", big.toString(), "-s", "1"), out, runs));
            } finally {
                Files.deleteIfExists(big);
            }
        }
        Files.deleteIfExists(out);
        return new ProcessTimes(rows);
    }

    private static List<String> args(final List<String> first, final String... more) {
        final List<String> a = new ArrayList<>(first);
        a.addAll(List.of(more));
        return a;
    }

    private static Row time(final String what, final List<String> arguments, final Path out, final int runs)
            throws IOException, InterruptedException {
        // As java -jar runs it: with the package the jar's manifest opens.
        final List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "--add-opens", Release.OPENS + "=ALL-UNNAMED", "-cp", System.getProperty("java.class.path"),
                "raytracer.core.def.Main"));
        command.addAll(arguments);
        command.addAll(List.of("--quiet", "-o", out.toString()));
        final double[] seconds = new double[runs];
        final Path log = Files.createTempFile(out.getParent(), "process", ".log");
        try {
            for (int r = 0; r < runs; r++) {
                final long t0 = System.nanoTime();
                final Process p = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
                final int code = p.waitFor();
                seconds[r] = (System.nanoTime() - t0) / 1e9;
                if (code != 0)
                    return new Row(what, shown(arguments, out.getParent()), r + 1, Double.NaN, Double.NaN,
                            "exit " + code + ": " + Files.readString(log).strip());
            }
        } finally {
            Files.deleteIfExists(log);
        }
        Arrays.sort(seconds);
        return new Row(what, shown(arguments, out.getParent()), runs, seconds[0], seconds[runs / 2], null);
    }

    /** The arguments as the table shows them: files of the results folder by their names alone. */
    private static String shown(final List<String> arguments, final Path dir) {
        final String prefix = dir.toString() + File.separator;
        return String.join(" ", arguments.stream().map(a -> a.startsWith(prefix) ? a.substring(prefix.length()) : a).toList());
    }

    String markdown() {
        final StringBuilder b = new StringBuilder("| command line | runs | best s | median s |\n| --- | ---: | ---: | ---: |\n");
        for (final Row r : rows) {
            final String what = r.what() + (r.arguments().isEmpty() ? "" : " (`" + r.arguments() + "`)");
            b.append(r.failure() != null
                    ? String.format(Locale.ROOT, "| %s | %d | failed: %s | |%n", what, r.runs(), r.failure())
                    : String.format(Locale.ROOT, "| %s | %d | %.2f | %.2f |%n", what, r.runs(), r.bestS(), r.medianS()));
        }
        return b.toString();
    }
}
