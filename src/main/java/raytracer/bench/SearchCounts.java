package raytracer.bench;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import raytracer.compile.SearchTests;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.engine.Query;
import raytracer.render.TileRenderer;

/**
 * The box and triangle tests of each configuration's camera and shadow rays. They are counted in a
 * JVM of their own, started with counting on ({@link Query#COUNTING}), so that the timed renders
 * run the code without it; this class is also that JVM's main, rendering each configuration once.
 */
final class SearchCounts {

    private static final String LINE = "@search-tests ";

    private SearchCounts() {
    }

    /** The counts of every configuration the benchmark measures on the scenes, by scene and label. */
    static Map<String, SearchTests> measure(final Set<BenchScene> scenes, final boolean quick)
            throws IOException, InterruptedException {
        final List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-Draytracer.countSearchTests=true", "-cp", System.getProperty("java.class.path"),
                SearchCounts.class.getName(), Boolean.toString(quick)));
        for (final BenchScene s : scenes)
            command.add(s.id);
        final Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        final Map<String, SearchTests> counts = new HashMap<>();
        final StringBuilder other = new StringBuilder();
        try (BufferedReader in = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
            for (String line; (line = in.readLine()) != null;) {
                if (!line.startsWith(LINE)) {
                    other.append(line).append('\n');
                    continue;
                }
                final String[] f = line.substring(LINE.length()).split("\t");
                counts.put(f[0], new SearchTests(Long.parseLong(f[1]), Long.parseLong(f[2]), Long.parseLong(f[3]),
                        Long.parseLong(f[4]), Long.parseLong(f[5]), Long.parseLong(f[6])));
            }
        }
        if (p.waitFor() != 0)
            throw new IOException("the counting JVM failed (exit " + p.exitValue() + "):\n" + other);
        return counts;
    }

    static String key(final BenchScene scene, final Config config) {
        return scene.id + " " + config.label();
    }

    /** The counting JVM: args quick (true or false) and scene ids; a line per configuration. */
    public static void main(final String[] args) throws Exception {
        if (!Query.COUNTING)
            throw new IllegalStateException("start this JVM with -Draytracer.countSearchTests=true");
        final Bench bench = new Bench(Boolean.parseBoolean(args[0]));
        for (int i = 1; i < args.length; i++) {
            final BenchScene scene = BenchScene.byId(args[i]);
            for (final Config config : bench.configs(scene)) {
                if (!config.accelerator().compiled)
                    continue;
                final Scene traced = config.traced(config.scene(scene, bench.width(), bench.height(), bench.quick()));
                final Renderer r = config.renderer(traced, bench.width(), bench.height());
                TileRenderer.render(r, bench.width(), bench.height(), config.threads());
                final SearchTests t = r.searchTests();
                System.out.println(LINE + key(scene, config) + "\t" + t.cameraRays() + "\t" + t.cameraBoxTests() + "\t"
                        + t.cameraTriangleTests() + "\t" + t.shadowRays() + "\t" + t.shadowBoxTests() + "\t"
                        + t.shadowTriangleTests());
            }
        }
    }
}
