package raytracer.bench;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import raytracer.pixels.StopRule;
import raytracer.sampling.SamplePattern;

/** The benchmark's tables. */
final class ResultTables {

    private ResultTables() {
    }

    static String markdown(final List<Bench.Result> results, final Map<BenchScene, Double> truthErrors,
            final List<KernelAccuracy.Row> kernels,
            final ObjSpeed objSpeed, final ProcessTimes processes, final boolean quick, final int width, final int height,
            final int runs, final double seconds) {
        final StringBuilder b = new StringBuilder();
        b.append("# Benchmark: render time against error\n\n");
        b.append(String.format(Locale.ROOT,
                "%s mode, %dx%d, warm time = median of %d renders after the cold one and " + Bench.WARM_UPS
                        + " untimed warm-ups (none for the linear search); cold = the first render of a configuration "
                        + "(all run in one JVM), counting its rays; build = loading the model and building the course "
                        + "BVH or compiling the scene; errors on the "
                        + "0–255 scale against a ground truth of %s stratified-jitter samples per pixel "
                        + "(two independent halves); %d cores; %.0f s in all.%s%n%n",
                quick ? "Quick" : "Full", width, height, runs,
                quick ? "2 × " + Bench.QUICK_TRUTH_SAMPLES + "×" + Bench.QUICK_TRUTH_SAMPLES + " (rendered on the fly)"
                        : "2 × " + Bench.TRUTH_SAMPLES + "×" + Bench.TRUTH_SAMPLES + " (reference/bench)",
                Runtime.getRuntime().availableProcessors(), seconds,
                quick ? " Quick mode: small images and few runs, so its times are indicative only." : ""));
        b.append("Sampler: where a pixel's samples go (course: the course's grid; jitter: one random sample per cell; "
                + "sobol: Owen-scrambled Sobol points). Stop: corners = the corner rule (`--adaptive`); error < L = "
                + "samples in batches until the pixel's estimated standard error is below L levels (`--max-error L`), "
                + "at least " + StopRule.ErrorBelow.DEFAULT_MIN_SAMPLES + "; in brackets the samples per pixel it took on average, of at most "
                + "the spp column. Errors take each 8-bit level v of a render at v + 0.5, the middle of the values it "
                + "stands for, so a channel's largest possible error is 255.5.\n\n");
        b.append("Each ground truth's own error (RMSE, estimated from its two halves): ");
        final List<String> own = new ArrayList<>();
        for (final Map.Entry<BenchScene, Double> e : truthErrors.entrySet())
            own.add(String.format(Locale.ROOT, "%s %.3f", e.getKey().id, e.getValue()));
        b.append(String.join(", ", own)).append(".\n\n");
        b.append("| scene | model | accelerator | sampler | stop | spp | threads | build ms | cold ms | warm ms | primary rays"
                + " | shadow rays | M rays/s | peak heap MB | compiled B/tri | RMSE | PSNR dB | max err | > 2 levels"
                + " | box / tri tests per camera ray | box / tri tests per shadow ray |\n");
        b.append("| --- | --- | --- | --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
        for (final Bench.Result r : results)
            b.append(String.format(Locale.ROOT,
                    "| %s | %s | %s | %s | %s | %d×%d | %d | %.0f | %.0f | %.1f | %d | %d | %.2f | %.0f | %s | %.3f | %.1f | %.1f | %.2f %% | %s | %s |%n",
                    r.scene().id, r.model(), r.config().accelerator().label, r.config().sampler().id(),
                    stop(r), r.config().superSample(), r.config().superSample(), r.config().threads(),
                    r.buildMs(), r.coldMs(),
                    r.warmMs(), r.primaryRays(), r.shadowRays(), r.raysPerSecond() / 1e6, r.peakHeapMb(),
                    Double.isNaN(r.compiledBytesPerTriangle()) ? "" : String.format(Locale.ROOT, "%.1f",
                            r.compiledBytesPerTriangle()),
                    r.error().rmse(), r.error().psnr(),
                    r.error().maxAbs(), 100 * r.error().shareOver2(),
                    tests(r.tests().cameraBoxTests(), r.tests().cameraTriangleTests(), r.tests().cameraRays()),
                    tests(r.tests().shadowBoxTests(), r.tests().shadowTriangleTests(), r.tests().shadowRays())));
        b.append("\n## Speed-up of the compiled engine over the course BVH (same scene, samples and threads)\n\n");
        b.append("| scene | spp | threads | course BVH ms | compiled ms | speed-up |\n| --- | --- | --- | ---: | ---: | ---: |\n");
        for (final Bench.Result c : results) {
            if (c.config().accelerator() != Config.Accelerator.COMPILED || c.config().adaptive()
                    || c.config().sampler() != SamplePattern.COURSE)
                continue;
            for (final Bench.Result o : results)
                if (o.scene() == c.scene() && o.config().accelerator() == Config.Accelerator.COURSE_BVH && !o.config().adaptive()
                        && o.config().superSample() == c.config().superSample()
                        && o.config().threads() == c.config().threads())
                    b.append(String.format(Locale.ROOT, "| %s | %d×%d | %d | %.1f | %.1f | %.2f× |%n", c.scene().id,
                            c.config().superSample(), c.config().superSample(), c.config().threads(), o.warmMs(),
                            c.warmMs(), o.warmMs() / c.warmMs()));
        }
        samplers(b, results);
        b.append("\n## Geometry kernels against an exact reference\n\n");
        b.append("Relative distance error of the hits both find; false misses among rays aimed to hit, false hits among"
                + " rays aimed to miss (by a clear margin). Distances 1 … 10⁵, world offsets 0 … 10⁵.\n\n");
        b.append("| shape | kernel | rays | median rel. error | max rel. error | false misses | false hits |\n");
        b.append("| --- | --- | ---: | ---: | ---: | ---: | ---: |\n");
        for (final KernelAccuracy.Row k : kernels)
            b.append(String.format(Locale.ROOT, "| %s | %s | %d | %.2e | %.2e | %.3f %% | %.3f %% |%n", k.shape(),
                    k.kernel(), k.rays(), k.medianError(), k.maxError(), 100 * k.falseMisses(), 100 * k.falseHits()));
        b.append("\nNanoseconds per kernel call come from JMH: `mvn -B -ntp test-compile exec:exec@jmh`.\n");
        b.append(String.format(Locale.ROOT, "%n## OBJ reading%n%n%s%n", objSpeed.describe()));
        b.append(String.format(Locale.ROOT, "%n## Whole command-line renders%n%nEach a fresh JVM, "
                + "`java --add-opens <what the jar's manifest opens> -cp <this class path> raytracer.core.def.Main ARGS --quiet"
                + " -o …` (as `java -jar` runs it), timed from start to exit%s.%n%n%s",
                quick ? " (quick mode: indicative only)" : "", processes.markdown()));
        return b.toString();
    }

    /**
     * The samplers side by side: RMSE at equal samples per pixel, and for each point of the course
     * grid's Pareto front the best that jitter or Sobol (adaptive or not) reach in no more time.
     */
    private static void samplers(final StringBuilder b, final List<Bench.Result> results) {
        final int cores = Runtime.getRuntime().availableProcessors();
        final List<Bench.Result> engine = results.stream().filter(r -> r.config().threads() == cores
                && r.config().accelerator() == Config.Accelerator.COMPILED).toList();
        b.append("\n## Samplers at equal samples per pixel (compiled engine, all cores)\n\n");
        final List<SamplePattern> seeded = SamplePattern.seeded();
        b.append("| scene | spp | course grid RMSE |");
        seeded.forEach(p -> b.append(' ').append(p.id()).append(" RMSE |"));
        b.append("\n| --- | --- | ---: |").append(" ---: |".repeat(seeded.size())).append('\n');
        for (final Bench.Result grid : engine) {
            if (grid.config().sampler() != SamplePattern.COURSE || grid.config().adaptive())
                continue;
            final List<Bench.Result> others = seeded.stream().map(p -> fixed(engine, grid, p)).toList();
            if (others.contains(null))
                continue;
            b.append(String.format(Locale.ROOT, "| %s | %d | %.3f |", grid.scene().id,
                    grid.config().superSample() * grid.config().superSample(), grid.error().rmse()));
            others.forEach(o -> b.append(' ').append(relative(o, grid)).append(" |"));
            b.append('\n');
        }
        b.append("\n## The course grid's Pareto front against " + SamplePattern.listed(seeded, "and")
                + " in no more time\n\n");
        b.append("| scene | course grid config | its ms | its RMSE | best "
                + String.join("/", seeded.stream().map(SamplePattern::id).toList()) + " config within that time | its ms |"
                + " its RMSE |\n| --- | --- | ---: | ---: | --- | ---: | ---: |\n");
        final Map<BenchScene, List<Bench.Result>> byScene = new LinkedHashMap<>();
        for (final Bench.Result r : engine)
            byScene.computeIfAbsent(r.scene(), s -> new ArrayList<>()).add(r);
        for (final List<Bench.Result> rs : byScene.values()) {
            final List<Bench.Result> others = rs.stream().filter(r -> r.config().sampler() != SamplePattern.COURSE).toList();
            for (final Bench.Result g : pareto(rs.stream().filter(r -> r.config().sampler() == SamplePattern.COURSE).toList())) {
                final Bench.Result best = others.stream().filter(o -> o.warmMs() <= g.warmMs())
                        .min(Comparator.comparingDouble(o -> o.error().rmse())).orElse(null);
                b.append(String.format(Locale.ROOT, "| %s | %s | %.1f | %.3f | %s | %s | %s |%n", g.scene().id, name(g),
                        g.warmMs(), g.error().rmse(), best == null ? "none as fast" : name(best),
                        best == null ? "" : String.format(Locale.ROOT, "%.1f", best.warmMs()),
                        best == null ? "" : String.format(Locale.ROOT, "%.3f", best.error().rmse())));
            }
        }
    }

    private static Bench.Result fixed(final List<Bench.Result> rs, final Bench.Result like, final SamplePattern sampler) {
        return rs.stream().filter(r -> r.scene() == like.scene() && r.config().sampler() == sampler
                && !r.config().errorDriven() && r.config().superSample() == like.config().superSample()).findFirst()
                .orElse(null);
    }

    private static String relative(final Bench.Result r, final Bench.Result to) {
        return String.format(Locale.ROOT, "%.3f (%+.0f %%)", r.error().rmse(), 100 * (r.error().rmse() / to.error().rmse() - 1));
    }

    private static String name(final Bench.Result r) {
        final Config c = r.config();
        return c.sampler().id() + " " + c.superSample() + "×" + c.superSample() + (c.stopping().isEmpty() ? ""
                : ", " + c.stopping());
    }

    /** The stop rule with the samples per pixel it took on average. */
    private static String stop(final Bench.Result r) {
        return r.config().stopping().isEmpty() ? ""
                : String.format(Locale.ROOT, "%s (%.1f spp)", r.config().stopping(), r.samplesPerPixel());
    }

    static String csv(final List<Bench.Result> results) {
        final StringBuilder b = new StringBuilder("scene,model,accelerator,sampler,stop,max_error_levels,spp,mean_spp,threads,build_ms,cold_ms,warm_ms,"
                + "primary_rays,shadow_rays,rays_per_s,peak_heap_mb,compiled_bytes_per_triangle,rmse,psnr_db,max_abs_error,"
                + "share_over_2_levels,box_tests_per_camera_ray,triangle_tests_per_camera_ray,box_tests_per_shadow_ray,"
                + "triangle_tests_per_shadow_ray\n");
        for (final Bench.Result r : results)
            b.append(String.format(Locale.ROOT, "%s,\"%s\",%s,%s,%s,%s,%d,%.2f,%d,%.3f,%.3f,%.3f,%d,%d,%.0f,%.1f,%.1f,%.5f,%.3f,%.3f,%.6f,%s,%s,%s,%s%n",
                    r.scene().id, r.model(), r.config().accelerator().name(), r.config().sampler().id(),
                    r.config().adaptive() ? "corners" : r.config().errorDriven() ? "error" : "",
                    r.config().errorDriven() ? Float.toString(r.config().maxError()) : "",
                    r.config().superSample(), r.samplesPerPixel(),
                    r.config().threads(), r.buildMs(), r.coldMs(), r.warmMs(), r.primaryRays(), r.shadowRays(),
                    r.raysPerSecond(), r.peakHeapMb(), r.compiledBytesPerTriangle(), r.error().rmse(), r.error().psnr(), r.error().maxAbs(),
                    r.error().shareOver2(), perRay(r.tests().cameraBoxTests(), r.tests().cameraRays()),
                    perRay(r.tests().cameraTriangleTests(), r.tests().cameraRays()),
                    perRay(r.tests().shadowBoxTests(), r.tests().shadowRays()),
                    perRay(r.tests().shadowTriangleTests(), r.tests().shadowRays())));
        return b.toString();
    }

    /** "5.16 / 1.00": box and triangle tests per ray; empty where none were counted. */
    private static String tests(final long boxes, final long triangles, final long rays) {
        return rays == 0 ? "" : perRay(boxes, rays) + " / " + perRay(triangles, rays);
    }

    /** Tests per ray with two decimals; empty where none were counted (the course's path, or no such rays). */
    private static String perRay(final long tests, final long rays) {
        return rays == 0 ? "" : String.format(Locale.ROOT, "%.2f", (double) tests / rays);
    }

    /** The configurations no other one beats in both time and error, by increasing time. */
    static List<Bench.Result> pareto(final List<Bench.Result> results) {
        final List<Bench.Result> sorted = new ArrayList<>(results);
        sorted.sort(Comparator.comparingDouble(Bench.Result::warmMs));
        final List<Bench.Result> front = new ArrayList<>();
        double best = Double.POSITIVE_INFINITY;
        for (final Bench.Result r : sorted)
            if (r.error().rmse() < best) {
                front.add(r);
                best = r.error().rmse();
            }
        return front;
    }
}
