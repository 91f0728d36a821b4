package raytracer.bench;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.EnumSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.IVersionProvider;
import picocli.CommandLine.Mixin;
import raytracer.compile.CompiledScene;
import raytracer.compile.SearchTests;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.engine.Shapes;
import raytracer.pixels.StopRule;
import raytracer.provenance.Release;
import raytracer.render.TileRenderer;
import raytracer.sampling.SamplePattern;

/**
 * The benchmark: render time against error for every render configuration the project has, on fixed
 * scenes, against stored ground truths; plus the geometry kernels' accuracy. Writes results.csv,
 * results.md (also printed) and time-vs-error.png. With --regenerate-references it renders the
 * chosen scenes' stored ground truths again, and only that.
 *
 * <pre>java -cp target/raytracer.jar raytracer.bench.Bench [--quick] [--out DIR] [--scene NAME]... [--regenerate-references]</pre>
 */
public final class Bench {

    static final int WIDTH = 640, HEIGHT = 480, QUICK_WIDTH = 160, QUICK_HEIGHT = 120;
    /**
     * Samples per pixel, per axis, of each of a ground truth's two halves: 32 × 32 (2 × 1,024 in all)
     * for the stored ones, 16 × 16 for the quick mode's on-the-fly ones.
     */
    static final int TRUTH_SAMPLES = 32, QUICK_TRUTH_SAMPLES = 16;
    /** The error thresholds (0–255 levels) of the error-driven configurations, at 8 × 8 samples at most. */
    static final float[] MAX_ERRORS = { 32, 16, 8 }, QUICK_MAX_ERRORS = { 16 };
    static final int ERROR_DRIVEN_SAMPLES = 8;
    static final Path REFERENCES = Path.of("reference/bench");
    /** Untimed renders between the cold one and the timed ones. */
    static final int WARM_UPS = 3;

    /** One measured configuration. */
    record Result(BenchScene scene, String model, Config config, int pixels, double buildMs, double coldMs,
            double warmMs, long primaryRays, long shadowRays, double peakHeapMb, double compiledBytesPerTriangle,
            ErrorStats error, SearchTests tests) {

        /** Camera rays per pixel: what the adaptive rules took on average (shaders of these scenes spawn none). */
        double samplesPerPixel() {
            return (double) primaryRays / pixels;
        }

        double raysPerSecond() {
            return (primaryRays + shadowRays) / (warmMs / 1e3);
        }
    }

    private final boolean quick;
    private final int width, height, runs;
    private final int cores = Runtime.getRuntime().availableProcessors();

    Bench(final boolean quick) {
        this.quick = quick;
        this.width = quick ? QUICK_WIDTH : WIDTH;
        this.height = quick ? QUICK_HEIGHT : HEIGHT;
        this.runs = quick ? 2 : 5;
    }

    boolean quick() {
        return quick;
    }

    int width() {
        return width;
    }

    int height() {
        return height;
    }

    /** {@code java -cp raytracer.jar raytracer.bench.Bench [OPTIONS]}: the same as the command line's {@code bench}. */
    public static void main(final String[] args) {
        final CommandLine cli = new CommandLine(new Main());
        // One line naming the mistake, as the command line's own messages are.
        cli.setParameterExceptionHandler((e, arguments) -> {
            System.err.println("bench: " + e.getMessage().strip() + " (see --help)");
            return 2;
        });
        final int code = cli.execute(args);
        if (code != 0)
            System.exit(code);
    }

    @Command(name = "bench", mixinStandardHelpOptions = true, versionProvider = Main.class,
            description = BenchOptions.DESCRIPTION)
    private static final class Main implements Callable<Integer>, IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] { Release.version() };
        }

        @Mixin
        BenchOptions options;

        @Override
        public Integer call() throws Exception {
            return run(options);
        }
    }

    /** Everything one run measured. */
    record Run(List<Result> results, Map<BenchScene, Double> truthErrors, List<KernelAccuracy.Row> kernels,
            ObjSpeed objSpeed, ProcessTimes processes, double seconds) {
    }

    /** Runs the benchmark; returns the exit code. */
    public static int run(final BenchOptions options) throws Exception {
        final Bench bench = new Bench(options.quick);
        if (options.regenerate) {
            bench.regenerate(options.scenes());
            return 0;
        }
        final Path out = options.out();
        System.out.println(bench.write(bench.measure(options.scenes(), out), out));
        System.out.println("wrote " + out.resolve("results.md") + ", results.csv and time-vs-error.png");
        return 0;
    }

    /** Writes results.md, results.csv and time-vs-error.png into out; returns the markdown. */
    String write(final Run run, final Path out) throws IOException {
        final String md = ResultTables.markdown(run.results, run.truthErrors, run.kernels, run.objSpeed, run.processes,
                quick, width, height, runs, run.seconds);
        Files.writeString(out.resolve("results.md"), md);
        Files.writeString(out.resolve("results.csv"), ResultTables.csv(run.results));
        TimeErrorPlot.write(run.results, out.resolve("time-vs-error.png"));
        return md;
    }

    /** Measures the scenes' configurations, the kernels, OBJ reading and whole renders; scratch files go to out. */
    Run measure(final Set<BenchScene> scenes, final Path out) throws Exception {
        final long start = System.nanoTime();
        final List<Result> results = new ArrayList<>();
        final Map<BenchScene, Double> truthErrors = new EnumMap<>(BenchScene.class);
        System.err.println("bench: counting the searches' box and triangle tests, in a JVM of their own");
        final Map<String, SearchTests> tests = SearchCounts.measure(scenes, quick);
        for (final BenchScene scene : scenes)
            results.addAll(measure(scene, truthErrors, tests));
        final List<KernelAccuracy.Row> kernels = KernelAccuracy.measure(quick ? 2000 : 20000, 20261213);
        Files.createDirectories(out);
        final ObjSpeed objSpeed = ObjSpeed.measure(out, quick);
        System.err.println("bench: whole command-line renders, each in a fresh JVM");
        final ProcessTimes processes = ProcessTimes.measure(out, quick);
        return new Run(results, truthErrors, kernels, objSpeed, processes, (System.nanoTime() - start) / 1e9);
    }

    /** The configurations worth measuring on a scene (a linear search over a million triangles is not). */
    List<Config> configs(final BenchScene scene) {
        final List<Config> configs = new ArrayList<>();
        final int[] samples = quick ? new int[] { 1, 3 } : new int[] { 1, 2, 3, 4 };
        for (final Config.Accelerator a : Config.Accelerator.values()) {
            if (a == Config.Accelerator.LIST && (quick || scene != BenchScene.COURSE))
                continue;
            for (final int s : samples)
                if (a != Config.Accelerator.LIST || s == 1)
                    configs.add(new Config(a, s, cores));
        }
        for (final int s : samples)
            if (s >= 3)
                configs.add(Config.cornerRule(s, cores));
        for (final SamplePattern p : SamplePattern.seeded())
            for (final int s : samples)
                configs.add(Config.sampled(p, s, cores, StopRule.ALL));
        for (final SamplePattern p : SamplePattern.seeded())
            for (final float e : quick ? QUICK_MAX_ERRORS : MAX_ERRORS)
                configs.add(Config.sampled(p, ERROR_DRIVEN_SAMPLES, cores,
                        new StopRule.ErrorBelow(e, StopRule.ErrorBelow.DEFAULT_MIN_SAMPLES)));
        if (cores > 1) {
            configs.add(new Config(Config.Accelerator.COMPILED, 2, 1));
            if (scene != BenchScene.BIGMESH || !quick)
                configs.add(new Config(Config.Accelerator.COURSE_BVH, 2, 1));
        }
        return configs;
    }

    private List<Result> measure(final BenchScene scene, final Map<BenchScene, Double> truthErrors,
            final Map<String, SearchTests> tests) throws Exception {
        final GroundTruth truth = truth(scene);
        truthErrors.put(scene, quick ? truth.ownError() : Manifest.ownError(truthFile(scene)));
        final List<Result> results = new ArrayList<>();
        for (final Config config : configs(scene)) {
            System.err.printf(Locale.ROOT, "bench: %s, %s%n", scene.id, config.label());
            System.gc();
            resetPeakHeap();
            final long t0 = System.nanoTime();
            final Scene built = config.scene(scene, width, height, quick);
            final Scene traced = config.traced(built);
            final long t1 = System.nanoTime();
            final Renderer cold = config.renderer(traced, width, height);
            final int[] first = TileRenderer.render(cold, width, height, config.threads());
            final long t2 = System.nanoTime();
            final Renderer warm = config.renderer(traced, width, height);
            // Untimed renders first, so that the JIT has compiled this configuration's code (the linear
            // search, at ten seconds a render, is warm after its cold render).
            final int warmUps = config.accelerator() == Config.Accelerator.LIST ? 0 : WARM_UPS;
            for (int r = 0; r < warmUps; r++)
                TileRenderer.render(warm, width, height, config.threads());
            final double[] times = new double[runs];
            int[] image = first;
            for (int r = 0; r < runs; r++) {
                final long s = System.nanoTime();
                image = TileRenderer.render(warm, width, height, config.threads());
                times[r] = (System.nanoTime() - s) / 1e6;
            }
            Arrays.sort(times);
            results.add(new Result(scene, scene.modelName(quick), config, width * height, (t1 - t0) / 1e6, (t2 - t1) / 1e6,
                    times[runs / 2], cold.primaryRays(), cold.shadowRays(), peakHeapMb(),
                    bytesPerTriangle(traced), ErrorStats.of(image, truth),
                    tests.getOrDefault(SearchCounts.key(scene, config), SearchTests.NONE)));
        }
        return results;
    }

    /** The stored ground truth (rendered first if it is missing); in quick mode one made on the fly. */
    private GroundTruth truth(final BenchScene scene) throws Exception {
        if (quick) {
            System.err.printf("bench: %s ground truth at %dx%d, %dx%d samples%n", scene.id, width, height,
                    QUICK_TRUTH_SAMPLES, QUICK_TRUTH_SAMPLES);
            return GroundTruth.render(scene.build(Config.Accelerator.COMPILED.form, width, height, true), width, height,
                    QUICK_TRUTH_SAMPLES, cores);
        }
        final Path file = truthFile(scene);
        if (!Files.exists(file))
            regenerate(EnumSet.of(scene));
        return GroundTruth.read(file);
    }

    /** Ground truths of scenes with the course's bunny are course data derived; they stay out of the repository. */
    private static Path truthFile(final BenchScene scene) {
        final boolean bunny = scene.model(false) != null && scene.modelName(false).contains("bunny");
        return bunny ? Path.of("bench-results", "references", scene.id + "-bunny.png")
                : REFERENCES.resolve(scene.id + ".png");
    }

    private void regenerate(final Set<BenchScene> scenes) throws IOException {
        for (final BenchScene scene : scenes) {
            final Path file = truthFile(scene);
            System.err.printf("bench: rendering the ground truth of %s (%dx%d, 2 x %dx%d jittered samples) into %s%n",
                    scene.id, WIDTH, HEIGHT, TRUTH_SAMPLES, TRUTH_SAMPLES, file);
            final long t0 = System.nanoTime();
            final GroundTruth truth = GroundTruth.render(scene.build(Config.Accelerator.COMPILED.form, WIDTH, HEIGHT,
                    false), WIDTH, HEIGHT, TRUTH_SAMPLES, cores);
            truth.write(file);
            Manifest.record(file, scene, scene.modelName(false), WIDTH, HEIGHT, TRUTH_SAMPLES, truth.ownError(),
                    (System.nanoTime() - t0) / 1e9);
        }
    }

    /** The compiled form's size per triangle; NaN for a scene that is not compiled. */
    private static double bytesPerTriangle(final Scene traced) {
        if (!(traced instanceof CompiledScene))
            return Double.NaN;
        final Shapes g = ((CompiledScene) traced).shapes();
        return g.triangleCount() == 0 ? Double.NaN : (double) g.bytes() / g.triangleCount();
    }

    private static void resetPeakHeap() {
        for (final MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans())
            if (pool.getType() == MemoryType.HEAP)
                pool.resetPeakUsage();
    }

    private static double peakHeapMb() {
        long peak = 0;
        for (final MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans())
            if (pool.getType() == MemoryType.HEAP)
                peak += pool.getPeakUsage().getUsed();
        return peak / (1024.0 * 1024.0);
    }
}
