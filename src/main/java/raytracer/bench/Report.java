package raytracer.bench;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.markers.SeriesMarkers;

import raytracer.image.Png;

/** The benchmark's tables and plot. */
final class Report {

    private Report() {
    }

    static String markdown(final List<Bench.Result> results, final List<KernelAccuracy.Row> kernels,
            final ObjSpeed objSpeed, final ProcessTimes processes, final boolean quick, final int width, final int height, final int runs, final double seconds) {
        final StringBuilder b = new StringBuilder();
        b.append("# Benchmark: render time against error\n\n");
        b.append(String.format(Locale.ROOT,
                "%s mode, %dx%d, warm time = median of %d renders after the cold one and " + Bench.WARM_UPS
                        + " untimed warm-ups (none for the linear search); cold = the first render of a configuration "
                        + "(all run in one JVM), counting its rays; build = loading the model and building the course "
                        + "BVH or compiling the scene; errors on the "
                        + "0–255 scale against a ground truth of %s samples per pixel; %d cores; %.0f s in all.%n%n",
                quick ? "Quick" : "Full", width, height, runs,
                quick ? Bench.QUICK_TRUTH_SAMPLES + "×" + Bench.QUICK_TRUTH_SAMPLES + " (rendered on the fly)"
                        : Bench.TRUTH_SAMPLES + "×" + Bench.TRUTH_SAMPLES + " (reference/bench)",
                Runtime.getRuntime().availableProcessors(), seconds));
        b.append("| scene | model | accelerator | spp | threads | build ms | cold ms | warm ms | primary rays | shadow rays"
                + " | M rays/s | peak heap MB | compiled B/tri | RMSE | PSNR dB | max err | > 2 levels |\n");
        b.append("| --- | --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
        for (final Bench.Result r : results)
            b.append(String.format(Locale.ROOT,
                    "| %s | %s | %s | %d×%d | %d | %.0f | %.0f | %.1f | %d | %d | %.2f | %.0f | %s | %.3f | %.1f | %.1f | %.2f %% |%n",
                    r.scene().id, r.model(), r.config().accelerator().label + (r.config().adaptive() ? ", adaptive" : ""),
                    r.config().superSample(), r.config().superSample(), r.config().threads(), r.buildMs(), r.coldMs(),
                    r.warmMs(), r.primaryRays(), r.shadowRays(), r.raysPerSecond() / 1e6, r.peakHeapMb(),
                    Double.isNaN(r.compiledBytesPerTriangle()) ? "" : String.format(Locale.ROOT, "%.1f",
                            r.compiledBytesPerTriangle()),
                    r.error().rmse(), r.error().psnr(),
                    r.error().maxAbs(), 100 * r.error().shareOver2()));
        b.append("\n## Speed-up of the compiled engine over the course BVH (same scene, samples and threads)\n\n");
        b.append("| scene | spp | threads | course BVH ms | compiled ms | speed-up |\n| --- | --- | --- | ---: | ---: | ---: |\n");
        for (final Bench.Result c : results) {
            if (c.config().accelerator() != Config.Accelerator.COMPILED || c.config().adaptive())
                continue;
            for (final Bench.Result o : results)
                if (o.scene() == c.scene() && o.config().accelerator() == Config.Accelerator.COURSE_BVH && !o.config().adaptive()
                        && o.config().superSample() == c.config().superSample()
                        && o.config().threads() == c.config().threads())
                    b.append(String.format(Locale.ROOT, "| %s | %d×%d | %d | %.1f | %.1f | %.2f× |%n", c.scene().id,
                            c.config().superSample(), c.config().superSample(), c.config().threads(), o.warmMs(),
                            c.warmMs(), o.warmMs() / c.warmMs()));
        }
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
                + "`java -cp <this class path> raytracer.core.def.Main ARGS --quiet -o …`, timed from start to exit%s.%n%n%s",
                quick ? " (quick mode: indicative only)" : "", processes.markdown()));
        return b.toString();
    }

    static String csv(final List<Bench.Result> results) {
        final StringBuilder b = new StringBuilder("scene,model,accelerator,spp,threads,build_ms,cold_ms,warm_ms,"
                + "primary_rays,shadow_rays,rays_per_s,peak_heap_mb,compiled_bytes_per_triangle,rmse,psnr_db,max_abs_error,"
                + "share_over_2_levels\n");
        for (final Bench.Result r : results)
            b.append(String.format(Locale.ROOT, "%s,\"%s\",%s,%d,%d,%.3f,%.3f,%.3f,%d,%d,%.0f,%.1f,%.1f,%.5f,%.3f,%.3f,%.6f%n",
                    r.scene().id, r.model(), r.config().accelerator().name() + (r.config().adaptive() ? "_ADAPTIVE" : ""),
                    r.config().superSample(),
                    r.config().threads(), r.buildMs(), r.coldMs(), r.warmMs(), r.primaryRays(), r.shadowRays(),
                    r.raysPerSecond(), r.peakHeapMb(), r.compiledBytesPerTriangle(), r.error().rmse(), r.error().psnr(), r.error().maxAbs(),
                    r.error().shareOver2()));
        return b.toString();
    }

    /** Log-log: warm time against RMSE, a series per scene, each scene's Pareto front as a line. */
    static void plot(final List<Bench.Result> results, final Path file) throws IOException {
        final XYChart chart = new XYChartBuilder().width(900).height(600).title("Render time against error")
                .xAxisTitle("warm render time (ms, log)").yAxisTitle("RMSE against ground truth (0–255, log)").build();
        chart.getStyler().setXAxisLogarithmic(true);
        chart.getStyler().setYAxisLogarithmic(true);
        chart.getStyler().setLegendPosition(org.knowm.xchart.style.Styler.LegendPosition.OutsideE);
        final Map<BenchScene, List<Bench.Result>> byScene = new LinkedHashMap<>();
        for (final Bench.Result r : results)
            if (r.config().threads() == Runtime.getRuntime().availableProcessors())
                byScene.computeIfAbsent(r.scene(), s -> new ArrayList<>()).add(r);
        final java.awt.Color[] palette = { new java.awt.Color(0x1f77b4), new java.awt.Color(0xd62728),
                new java.awt.Color(0x2ca02c), new java.awt.Color(0x9467bd) };
        for (final Map.Entry<BenchScene, List<Bench.Result>> e : byScene.entrySet()) {
            final List<Bench.Result> rs = e.getValue();
            final java.awt.Color colour = palette[e.getKey().ordinal() % palette.length];
            final XYSeries points = chart.addSeries(e.getKey().id, rs.stream().mapToDouble(Bench.Result::warmMs).toArray(),
                    rs.stream().mapToDouble(r -> Math.max(1e-3, r.error().rmse())).toArray());
            points.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            points.setMarker(SeriesMarkers.CIRCLE);
            points.setMarkerColor(colour);
            final List<Bench.Result> front = pareto(rs);
            final XYSeries line = chart.addSeries(e.getKey().id + " Pareto front",
                    front.stream().mapToDouble(Bench.Result::warmMs).toArray(),
                    front.stream().mapToDouble(r -> Math.max(1e-3, r.error().rmse())).toArray());
            line.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
            line.setMarker(SeriesMarkers.NONE);
            line.setLineColor(colour);
        }
        final BufferedImage image = BitmapEncoder.getBufferedImage(chart);
        final int w = image.getWidth(), h = image.getHeight();
        Png.writeAtomically(image.getRGB(0, 0, w, h, null, 0, w), w, h, file);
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
