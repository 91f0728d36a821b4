package raytracer.bench;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.compile.SearchTests;

/** The benchmark's quick mode, on one scene, so that the benchmark cannot rot unnoticed. */
class BenchTest {

    @Test
    void main_quickCourse_writesTablesAndPlot(@TempDir final Path out) throws Exception {
        // The report goes to results.md, read below; on the console it would only bury what a failing test says.
        final PrintStream console = System.out, progress = System.err;
        try (PrintStream quiet = new PrintStream(OutputStream.nullOutputStream())) {
            System.setOut(quiet);
            System.setErr(quiet);
            Bench.main(new String[] { "--quick", "--scene", "course", "--out", out.toString() });
        } finally {
            System.setOut(console);
            System.setErr(progress);
        }

        final String md = Files.readString(out.resolve("results.md"));
        assertTrue(md.contains("| course |"), md);
        assertTrue(md.contains("compiled engine") && md.contains("course BVH"), md);
        assertTrue(md.contains("| compiled engine | course | corners ("), md);
        assertTrue(md.contains("| compiled engine | jitter |  | 3×3 |") && md.contains("| compiled engine | sobol |  | 1×1 |"), md);
        assertTrue(md.contains("| compiled engine | sobol | error < 16 ("), md);
        assertTrue(md.contains("Each ground truth's own error (RMSE, estimated from its two halves): course "), md);
        assertTrue(md.contains("| triangle | project (watertight)"), md);
        assertTrue(md.contains("| course scene, bundled model (`--width 160 --height 120`) | 1 |"), md);
        assertTrue(!md.contains("failed:"), md);
        final List<String> csv = Files.readAllLines(out.resolve("results.csv"));
        assertTrue(csv.size() > 4);
        assertTrue(csv.get(0).endsWith(",box_tests_per_camera_ray,triangle_tests_per_camera_ray,box_tests_per_shadow_ray,"
                + "triangle_tests_per_shadow_ray"), csv.get(0));
        // The compiled engine's rows have the counting JVM's figures, numbers in every column.
        assertTrue(csv.stream().anyMatch(l -> l.contains(",COMPILED,") && l.matches(".*(,[0-9]+\\.[0-9]{2}){4}")),
                String.join("\n", csv));
        assertTrue(Files.size(out.resolve("time-vs-error.png")) > 1000);
    }

    @Test
    void errorStats_perfectRender_hasNoError() {
        final int[] render = { 0x00FE00, 0x808080 };
        final float[] rgb = { 0.5f / 255, 254.5f / 255, 0.5f / 255, 128.5f / 255, 128.5f / 255, 128.5f / 255 };

        final ErrorStats e = ErrorStats.of(render, GroundTruthFixture.of(2, 1, rgb));

        assertTrue(e.rmse() < 0.01, "rmse " + e.rmse());
        assertTrue(e.shareOver2() == 0);
    }

    @Test
    void pareto_keepsOnlyUnbeatenConfigurations() {
        final Config c = new Config(Config.Accelerator.COMPILED, 1, 1);
        final Bench.Result fastBad = result(c, 10, 5), slowGood = result(c, 100, 1), slowBad = result(c, 200, 6);

        final var front = ResultTables.pareto(java.util.List.of(slowBad, slowGood, fastBad));

        assertTrue(front.equals(java.util.List.of(fastBad, slowGood)), front.toString());
    }

    private static Bench.Result result(final Config c, final double ms, final double rmse) {
        return new Bench.Result(BenchScene.HORIZON, "none", c, 1, 0, ms, ms, 1, 0, 1, Double.NaN, new ErrorStats(rmse, 0, 0, 0),
                SearchTests.NONE);
    }
}
