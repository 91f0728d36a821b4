package raytracer.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.List;
import java.util.concurrent.Callable;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.compile.SearchTests;

/** The benchmark's quick mode, on one scene, so that the benchmark cannot rot unnoticed. */
@Tag("project")
class BenchTest {

    /** Runs the action with the benchmark's progress and report out of the test's output. */
    private static <T> T quietly(final Callable<T> action) throws Exception {
        final PrintStream console = System.out, progress = System.err;
        try (PrintStream quiet = new PrintStream(OutputStream.nullOutputStream())) {
            System.setOut(quiet);
            System.setErr(quiet);
            return action.call();
        } finally {
            System.setOut(console);
            System.setErr(progress);
        }
    }

    @Test
    void measureAndWrite_quickCourse_everyConfigurationWithItsCountsInTablesCsvAndPlot(@TempDir final Path out)
            throws Exception {
        final Bench bench = new Bench(true);

        final Bench.Run run = quietly(() -> bench.measure(EnumSet.of(BenchScene.COURSE), out));
        bench.write(run, out);

        assertEquals(bench.configs(BenchScene.COURSE), run.results().stream().map(Bench.Result::config).toList());
        for (final Bench.Result r : run.results()) {
            assertTrue(r.warmMs() > 0 && r.primaryRays() >= r.pixels() / 4 && Double.isFinite(r.error().rmse()),
                    r.toString());
            // The compiled engine's rows carry the counting JVM's figures.
            assertEquals(r.config().accelerator().compiled, r.tests().cameraRays() > 0, r.toString());
        }
        assertTrue(Double.isFinite(run.truthErrors().get(BenchScene.COURSE)), run.truthErrors().toString());
        assertTrue(run.kernels().stream().anyMatch(k -> k.shape().equals("triangle") && k.kernel().startsWith("project")),
                run.kernels().toString());
        assertFalse(run.processes().rows().isEmpty());
        for (final ProcessTimes.Row p : run.processes().rows())
            assertNull(p.failure(), p.toString());
        final List<String> csv = Files.readAllLines(out.resolve("results.csv"));
        assertEquals(1 + run.results().size(), csv.size());
        assertTrue(csv.get(0).endsWith(",box_tests_per_camera_ray,triangle_tests_per_camera_ray,box_tests_per_shadow_ray,"
                + "triangle_tests_per_shadow_ray"), csv.get(0));
        assertTrue(Files.readString(out.resolve("results.md")).startsWith("# Benchmark"));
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

        final var front = ResultTables.pareto(List.of(slowBad, slowGood, fastBad));

        assertEquals(List.of(fastBad, slowGood), front);
    }

    private static Bench.Result result(final Config c, final double ms, final double rmse) {
        return new Bench.Result(BenchScene.HORIZON, "none", c, 1, 0, ms, ms, 1, 0, 1, Double.NaN, new ErrorStats(rmse, 0, 0, 0),
                SearchTests.NONE);
    }
}
