package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.image.Png;
import raytracer.sampling.SamplePattern;

@Tag("project")
class RenderCommandTest {

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();


    @Test
    void run_smallImage_writesPngAndReportsTimings() throws Exception {
        final Path png = dir.resolve("small.png");

        final int code = cli.run("-o", png.toString(), "--width", "64", "--height", "48", "-s", "1", "-t", "1");

        assertEquals(RenderCommand.OK, code, cli.errors());
        final int[] size = new int[2];
        Png.read(png, size);
        assertArrayEquals(new int[] { 64, 48 }, size);
        final String report = cli.out();
        assertTrue(report.contains("load") && report.contains("build") && report.contains("render"), report);
        assertTrue(report.contains("pebble"), report);
    }

    @Test
    void run_unknownOption_exitsTwoWithOneLine() {
        final int code = cli.run("--frobnicate");

        assertEquals(RenderCommand.USAGE, code);
        assertEquals(1, cli.errors().lines().count(), cli.errors());
        assertTrue(cli.errors().contains("--frobnicate"), cli.errors());
    }

    @Test
    void run_badNumbers_exitTwoNamingTheOption() {
        assertEquals(RenderCommand.USAGE, cli.run("--width", "abc"));
        assertTrue(cli.errors().contains("--width"), cli.errors());
        assertEquals(RenderCommand.USAGE, cli.run("-s", "0"));
        assertEquals(RenderCommand.USAGE, cli.run("--height", "-5"));
        assertEquals(RenderCommand.USAGE, cli.run("--threads"));
    }

    @Test
    void run_absurdSize_isRejectedBeforeWork() {
        assertEquals(RenderCommand.USAGE, cli.run("--width", "30000", "--height", "30000", "-s", "8"));
        assertTrue(cli.errors().contains("samples"), cli.errors());
    }

    @Test
    void run_missingModel_exitsTwoAndWritesNothing() {
        final Path png = dir.resolve("never.png");

        final int code = cli.run("--model", dir.resolve("missing.obj").toString(), "-o", png.toString());

        assertEquals(RenderCommand.USAGE, code);
        assertTrue(cli.errors().contains("missing.obj"), cli.errors());
        assertFalse(Files.exists(png));
    }

    @Test
    void run_brokenModel_exitsTwoNamingTheLineAndKeepsThePreviousImage() throws Exception {
        final Path model = dir.resolve("broken.obj");
        Files.writeString(model, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
        final Path png = dir.resolve("previous.png");
        Files.writeString(png, "the previous picture");

        final int code = cli.run("--model", model.toString(), "-o", png.toString());

        assertEquals(RenderCommand.USAGE, code);
        assertTrue(cli.errors().contains("broken.obj:4"), cli.errors());
        assertEquals("the previous picture", Files.readString(png));
        try (var files = Files.list(dir)) {
            assertEquals(2, files.count(), "no temporary file is left behind");
        }
    }

    @Test
    void run_outputInMissingDirectory_exitsTwo() {
        assertEquals(RenderCommand.USAGE, cli.run("-o", dir.resolve("no/such/dir/x.png").toString()));
        assertTrue(cli.errors().contains("does not exist"), cli.errors());
    }

    @Test
    void run_outputThatCannotBeWritten_exitsOneAfterRendering() {
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.isDirectory(Path.of("/proc/self")),
                "skipped: needs Linux's /proc, where no file can be created");

        final int code = cli.run("--width", "32", "--height", "24", "-s", "1", "-o", "/proc/picture.png", "--quiet");

        assertEquals(RenderCommand.FAILED, code);
        assertTrue(cli.errors().contains("cannot write '/proc/picture.png': cannot create a temporary file in /proc"),
                cli.errors());
    }

    @Test
    void run_help_listsTheCommandsAndExitsZero() {
        assertEquals(RenderCommand.OK, cli.run("--help"));
        final String help = cli.out();
        assertTrue(help.contains("render") && help.contains("bench") && help.contains("info"), help);
    }

    @Test
    void run_helpCommand_describesASubcommand() {
        assertEquals(RenderCommand.OK, cli.run("help", "render"));
        assertTrue(cli.out().contains("--supersample"));
    }

    @Test
    void run_renderHelp_listsTheOptions() {
        assertEquals(RenderCommand.OK, cli.run("render", "--help"));
        assertTrue(cli.out().contains("--supersample"));
    }

    @Test
    void run_version_onEverySubcommand() {
        for (final String command : new String[] { "render", "info" }) {
            cli.reset();
            assertEquals(RenderCommand.OK, cli.run(command, "--version"));
            assertTrue(cli.out().contains("raytracer"), command);
        }
    }

    @Test
    void run_info_describesTheCourseScene() {
        assertEquals(RenderCommand.OK, cli.run("info"));
        final String info = cli.out();
        assertTrue(info.contains("8193 triangles, 2 spheres, 1 plane"), info);
        assertTrue(info.contains("BVH:") && info.contains("bytes per triangle"), info);
    }

    @Test
    void run_courseSceneFileAtAnotherAspect_equalsTheBuiltInSceneAtThatSize() throws Exception {
        final Path file = dir.resolve("file.png"), builtIn = dir.resolve("built-in.png");

        assertEquals(RenderCommand.OK, cli.run("scenes/course.yaml", "--width", "64", "--height", "96", "-o", file.toString(),
                "--quiet"), cli.errors());
        assertEquals(RenderCommand.OK, cli.run("--width", "64", "--height", "96", "-o", builtIn.toString(), "--quiet"),
                cli.errors());

        assertArrayEquals(Png.read(builtIn, new int[2]), Png.read(file, new int[2]));
    }

    @Test
    void run_samplers_renderAndSayWhichInTheReport() throws Exception {
        // Every sampler that a seed moves; the course's grid, the default, is in every other test.
        for (final String sampler : SamplePattern.seeded().stream().map(SamplePattern::id).toList()) {
            cli.reset();
            final Path png = dir.resolve(sampler + ".png");

            final int code = cli.run("-o", png.toString(), "--width", "32", "--height", "24", "-s", "3", "--sampler",
                    sampler, "--seed", "5", "--max-error", "2", "--min-samples", "4");

            assertEquals(RenderCommand.OK, code, cli.errors());
            assertTrue(cli.out().contains(sampler + " sampler, seed 5, error-driven below 2.0 levels: "), cli.out());
            assertTrue(cli.out().contains(" samples per pixel (4 to 9)"), cli.out());
            assertTrue(Files.size(png) > 0);
        }
    }

    @Test
    void run_badSamplingOptions_exitTwoNamingTheOptionAndWriteNothing() {
        final Path png = dir.resolve("never.png");
        final String[][] bad = { { "--sampler", "halton" }, { "--seed", "-3" }, { "--max-error", "-1" },
                { "--max-error", "300" }, { "--min-samples", "4" }, { "--min-samples", "1", "--max-error", "1" }, { "--min-samples", "5000", "--max-error", "1" },
                { "--seed", "1000000001" },
                { "--adaptive", "--max-error", "1" }, { "--adaptive", "--sampler", "sobol" } };
        for (final String[] options : bad) {
            cli.reset();
            final String[] args = new String[options.length + 2];
            args[0] = "-o";
            args[1] = png.toString();
            System.arraycopy(options, 0, args, 2, options.length);

            assertEquals(RenderCommand.USAGE, cli.run(args), String.join(" ", options));
            assertEquals(1, cli.errors().lines().count(), cli.errors());
            assertTrue(cli.errors().contains(options[0]), String.join(" ", options) + ": " + cli.errors());
            assertFalse(Files.exists(png));
        }
    }

    @Test
    void run_seedWithTheCourseSampler_warnsThatItMovesNothing() {
        final int code = cli.run("-o", dir.resolve("s.png").toString(), "--width", "16", "--height", "12", "--seed", "4");

        assertEquals(RenderCommand.OK, code, cli.errors());
        assertTrue(cli.errors().contains("warning: --seed moves only the jitter and sobol samplers' samples"), cli.errors());
    }

    @Test
    void help_samplerAndSeed_nameEveryPattern() {
        assertEquals(RenderCommand.OK, cli.run("render", "--help"));

        final String help = cli.out().replaceAll("\\s+", " ");
        // The options' descriptions, after the synopsis that names them too.
        final String sampler = help.substring(help.lastIndexOf("--sampler=NAME"), help.lastIndexOf("--seed=N"));
        final String seed = help.substring(help.lastIndexOf("--seed=N"));
        for (final SamplePattern p : SamplePattern.values())
            assertTrue(sampler.contains(p.id()), p.id() + " is not in --sampler's help: " + sampler);
        for (final SamplePattern p : SamplePattern.seeded())
            assertTrue(seed.startsWith("--seed=N") && seed.substring(0, 120).contains(p.id()),
                    p.id() + " is not in --seed's help: " + seed.substring(0, 120));
    }
}
