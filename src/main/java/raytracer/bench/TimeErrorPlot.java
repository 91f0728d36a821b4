package raytracer.bench;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Predicate;

import org.knowm.xchart.AnnotationText;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.lines.SeriesLines;
import org.knowm.xchart.style.markers.Marker;
import org.knowm.xchart.style.markers.SeriesMarkers;

import raytracer.image.Png;
import raytracer.sampling.SamplePattern;

/**
 * The benchmark's plot, log-log: warm render time against RMSE, all cores. Colour says the scene,
 * the marker what was sampled how, the number beside a point its samples per pixel (for an
 * error-driven one: the mean it took, of the most it may take). Per scene a solid line joins the
 * Pareto front of the jitter and Sobol configurations, a dashed one that of the course's grid, so
 * the gap between them is what the other samplers buy.
 */
final class TimeErrorPlot {

    private static final Color[] SCENE_COLOURS = { new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c),
            new Color(0x9467bd) };

    /** What a point's marker stands for. */
    private record Kind(String label, Marker marker) {

        static final Kind COURSE_PATH = new Kind("course's own objects (list, course BVH)", SeriesMarkers.CROSS),
                GRID = new Kind("compiled, course grid", SeriesMarkers.CIRCLE),
                GRID_CORNERS = new Kind("compiled, course grid, corner rule", SeriesMarkers.OVAL);
        /** The markers of the seeded patterns, in their order, taking all samples and error-driven. */
        private static final Marker[] ALL_SAMPLES = { SeriesMarkers.SQUARE, SeriesMarkers.TRIANGLE_UP,
                SeriesMarkers.DIAMOND }, ERROR_DRIVEN = { SeriesMarkers.RECTANGLE, SeriesMarkers.TRIANGLE_DOWN,
                        SeriesMarkers.TRAPEZOID };

        /** Every kind, in the legend's order. */
        static List<Kind> all() {
            final List<Kind> all = new ArrayList<>(List.of(COURSE_PATH, GRID, GRID_CORNERS));
            for (final SamplePattern p : SamplePattern.seeded())
                all.add(seeded(p, false));
            for (final SamplePattern p : SamplePattern.seeded())
                all.add(seeded(p, true));
            return all;
        }

        private static Kind seeded(final SamplePattern p, final boolean errorDriven) {
            final int i = SamplePattern.seeded().indexOf(p) % ALL_SAMPLES.length;
            return errorDriven ? new Kind("compiled, " + p.id() + ", error-driven", ERROR_DRIVEN[i])
                    : new Kind("compiled, " + p.id(), ALL_SAMPLES[i]);
        }

        static Kind of(final Config c) {
            if (c.accelerator() != Config.Accelerator.COMPILED)
                return COURSE_PATH;
            if (c.sampler() == SamplePattern.COURSE)
                return c.adaptive() ? GRID_CORNERS : GRID;
            return seeded(c.sampler(), c.errorDriven());
        }
    }

    private TimeErrorPlot() {
    }

    static void write(final List<Bench.Result> results, final Path file) throws IOException {
        final XYChart chart = new XYChartBuilder().width(1200).height(800)
                .title("Render time against error (all cores; the number at a point: samples per pixel)")
                .xAxisTitle("warm render time, ms (log)").yAxisTitle("RMSE against the ground truth, 0–255 levels (log)")
                .build();
        final var style = chart.getStyler();
        style.setXAxisLogarithmic(true);
        style.setYAxisLogarithmic(true);
        style.setXAxisLogarithmicDecadeOnly(false);
        style.setYAxisLogarithmicDecadeOnly(false);
        style.setXAxisTickLabelsFormattingFunction(TimeErrorPlot::tickLabel);
        style.setYAxisTickLabelsFormattingFunction(TimeErrorPlot::tickLabel);
        style.setLegendPosition(Styler.LegendPosition.OutsideE);
        style.setChartBackgroundColor(Color.WHITE);
        style.setAnnotationTextFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
        style.setMarkerSize(9);

        final Map<BenchScene, List<Bench.Result>> byScene = new LinkedHashMap<>();
        for (final Bench.Result r : results)
            if (r.config().threads() == Runtime.getRuntime().availableProcessors() && r.error().rmse() > 0)
                byScene.computeIfAbsent(r.scene(), s -> new ArrayList<>()).add(r);
        legendOfMarkers(chart, byScene);
        for (final Map.Entry<BenchScene, List<Bench.Result>> e : byScene.entrySet()) {
            final Color colour = SCENE_COLOURS[e.getKey().ordinal() % SCENE_COLOURS.length];
            final List<Bench.Result> rs = e.getValue();
            line(chart, e.getKey().id + " (solid: front of " + SamplePattern.listed(SamplePattern.seeded(), "and") + ")",
                    ResultTables.pareto(only(rs, r -> r.config().sampler() != SamplePattern.COURSE)), colour, SeriesLines.SOLID,
                    true);
            final boolean first = e.getKey() == byScene.keySet().iterator().next();
            line(chart, first ? "dashed: the course grid's front" : e.getKey().id + " course grid front",
                    ResultTables.pareto(only(rs, r -> r.config().sampler() == SamplePattern.COURSE)), colour,
                    SeriesLines.DASH_DASH, first);
            for (final Kind kind : Kind.all()) {
                final List<Bench.Result> of = only(rs, r -> Kind.of(r.config()).equals(kind));
                if (of.isEmpty())
                    continue;
                final XYSeries points = chart.addSeries(e.getKey().id + " " + kind.label, times(of), errors(of));
                points.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
                points.setMarker(kind.marker);
                points.setMarkerColor(colour);
                points.setShowInLegend(false);
                for (final Bench.Result r : of)
                    chart.addAnnotation(new AnnotationText(samplesLabel(r), r.warmMs() * 1.09, r.error().rmse() * 1.06, false));
            }
        }
        final BufferedImage image = BitmapEncoder.getBufferedImage(chart);
        final int w = image.getWidth(), h = image.getHeight();
        Png.writeAtomically(image.getRGB(0, 0, w, h, null, 0, w), w, h, file);
    }

    /**
     * One grey legend entry per marker. A series needs points, so each sits on a point of its
     * kind and is drawn first, hidden under that point's coloured marker.
     */
    private static void legendOfMarkers(final XYChart chart, final Map<BenchScene, List<Bench.Result>> byScene) {
        for (final Kind kind : Kind.all())
            byScene.values().stream().flatMap(List::stream).filter(r -> Kind.of(r.config()).equals(kind)).findFirst()
                    .ifPresent(r -> {
                        final XYSeries s = chart.addSeries(kind.label, new double[] { r.warmMs() },
                                new double[] { r.error().rmse() });
                        s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
                        s.setMarker(kind.marker);
                        s.setMarkerColor(Color.GRAY);
                    });
    }

    private static void line(final XYChart chart, final String name, final List<Bench.Result> front, final Color colour,
            final BasicStroke stroke, final boolean inLegend) {
        if (front.isEmpty())
            return;
        final XYSeries line = chart.addSeries(name, times(front), errors(front));
        line.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
        line.setMarker(SeriesMarkers.NONE);
        line.setLineColor(colour);
        line.setLineStyle(stroke);
        line.setShowInLegend(inLegend);
    }

    private static List<Bench.Result> only(final List<Bench.Result> rs, final Predicate<Bench.Result> keep) {
        return rs.stream().filter(keep).toList();
    }

    private static double[] times(final List<Bench.Result> rs) {
        return rs.stream().mapToDouble(Bench.Result::warmMs).toArray();
    }

    private static double[] errors(final List<Bench.Result> rs) {
        return rs.stream().mapToDouble(r -> r.error().rmse()).toArray();
    }

    /** "16" for 4 × 4 samples; "23/64" for an error-driven pixel that took 23 of at most 64 on average. */
    private static String samplesLabel(final Bench.Result r) {
        final int most = r.config().superSample() * r.config().superSample();
        return r.config().errorDriven() || r.config().adaptive()
                ? String.format(Locale.ROOT, "%.0f/%d", r.samplesPerPixel(), most)
                : Integer.toString(most);
    }

    /** Labels at 1, 2 and 5 of each decade; the other ticks stay unlabelled. */
    static String tickLabel(final double v) {
        final double decade = Math.pow(10, Math.floor(Math.log10(v) + 1e-9));
        final double mantissa = v / decade;
        for (final int m : new int[] { 1, 2, 5 })
            if (Math.abs(mantissa - m) < 1e-6 * m)
                return v >= 1 ? String.format(Locale.ROOT, "%.0f", v) : String.format(Locale.ROOT, "%s", (float) v);
        return " ";
    }
}
