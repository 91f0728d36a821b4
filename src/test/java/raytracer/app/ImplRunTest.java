package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.check.Fixtures;

/** render --impl as a student runs it: the tool's Main on their classes, refused when there are none, bounded in time. */
@Tag("project")
class ImplRunTest {

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();

    @Test
    void render_implCarryingAMainOfItsOwn_runsTheToolsMain() throws Exception {
        // An Eclipse export carries the course's framework, its Main too, which opened a window.
        final Path bin = Fixtures.solution(dir, false, """
                package raytracer.core.def;

                public class Main {
                    public static void main(final String[] args) {
                        System.out.println("the student's Main");
                        System.exit(0);
                    }
                }
                """);
        final Path out = dir.resolve("mine.png");

        final int code = cli.run("render", "--impl", bin.toString(), "--width", "64", "--height", "48", "-o", out.toString());

        assertEquals(RenderCommand.OK, code, cli.out() + cli.errors());
        assertTrue(Files.isRegularFile(out), "no picture");
        assertFalse(cli.out().contains("the student's Main"), cli.out());
        assertTrue(cli.errors().contains("your copies of 1 framework classes are left out, the tool's are used: Main"),
                cli.errors());
    }

    @Test
    void render_implGivenAsAPathWithDots_findsTheClassesBelowIt() throws Exception {
        // "check ." in a project whose classes are in bin/ found none of them: files were looked up by prefix.
        final Path bin = Fixtures.solution(dir, false);
        final Path dotted = Path.of(".").resolve(Path.of("").toAbsolutePath().relativize(bin.getParent()))
                .resolve(".").resolve(bin.getFileName());
        final Path out = dir.resolve("dotted.png");

        final int code = cli.run("render", "--impl", dotted.toString(), "--width", "32", "--height", "24", "-o",
                out.toString());

        assertEquals(RenderCommand.OK, code, cli.out() + cli.errors());
        assertTrue(Files.isRegularFile(out), "no picture");
    }

    @Test
    void render_implFolderWithNothingOfTheCourse_isRefused() throws Exception {
        final Path empty = Files.createDirectories(dir.resolve("empty"));

        final int code = cli.run("render", "--impl", empty.toString(), "-o", dir.resolve("x.png").toString());

        assertEquals(RenderCommand.USAGE, code, cli.out() + cli.errors());
        assertTrue(cli.errors().startsWith("raytracer: --impl " + empty + ": nothing to render with: no impl sources or "
                + "classes of the course (GeomFactory.java, "), cli.errors());
        assertFalse(Files.exists(dir.resolve("x.png")));
    }

    @Test
    void render_implWhoseBvhNeverEnds_stopsAtTheTimeoutSayingWhere() throws Exception {
        final Path project = dir.resolve("project");
        Fixtures.solutionSources(project.resolve("impl"), false, Fixtures.HANGING_BVH);
        // A model read at once, so that the time goes to the BVH alone, however busy the machine.
        final Path model = Files.writeString(dir.resolve("one.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");

        final int code = cli.run("render", "--impl", project.toString(), "--model", model.toString(), "--timeout", "6",
                "--width", "32", "--height", "24", "-o", dir.resolve("never.png").toString());

        assertEquals(RenderCommand.FAILED, code, cli.out() + cli.errors());
        assertTrue(cli.errors().contains("raytracer: time-out after 6 s (--timeout): your code loops or is very slow at "
                + "BVH.buildBVH (BVH.java:"), cli.errors());
        assertFalse(Files.exists(dir.resolve("never.png")));
    }

    @Test
    void render_implWhoseBvhThrows_namesTheLineInTheStudentsCode() throws Exception {
        final Path bin = Fixtures.solution(dir, false, Fixtures.THROWING_BVH_HIT);

        final int code = cli.run("render", "--impl", bin.toString(), "--width", "32", "--height", "24", "-o",
                dir.resolve("t.png").toString());

        assertEquals(RenderCommand.FAILED, code, cli.out() + cli.errors());
        assertTrue(cli.errors().matches("(?s).*UnsupportedOperationException: This method has not yet been implemented\\. "
                + "at raytracer\\.core\\.def\\.BVH\\.hit \\(BVH\\.java:[0-9]+\\).*"), cli.errors());
    }

    @Test
    void check_outWithARenderThatFails_keepsTheExpectedPictureAndSaysWhyNotYours() throws Exception {
        final Path bin = Fixtures.solution(dir, false, Fixtures.THROWING_BVH_HIT);
        final Path pictures = dir.resolve("pictures");

        cli.run("check", "--impl", bin.toString(), "--sections", "fidelity", "--out", pictures.toString());

        assertTrue(Files.isRegularFile(pictures.resolve("expected.png")), cli.out());
        assertFalse(Files.exists(pictures.resolve("yours.png")));
        assertTrue(cli.out().contains("pictures of the course scene in " + pictures + ": expected.png; not there: "
                + "yours.png: the course scene was not rendered (ERROR: exception: "), cli.out());
    }

    @Test
    void render_implInterrupted_leavesNoTemporaryFolderAndNoProcess() throws Exception {
        final Path project = dir.resolve("project");
        Fixtures.solutionSources(project.resolve("impl"), false, Fixtures.HANGING_BVH);
        final Path tmp = Files.createDirectories(dir.resolve("tmp"));
        final String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        final Process p = new ProcessBuilder(java, "-Djava.io.tmpdir=" + tmp, "-cp", System.getProperty("java.class.path"),
                "raytracer.core.def.Main", "render", "--impl", project.toString(), "--width", "32", "--height", "24", "-o",
                dir.resolve("never.png").toString()).redirectErrorStream(true).start();
        try (BufferedReader out = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
            for (String line = out.readLine(); line != null && !line.contains("rendering with your"); line = out.readLine()) {
                // What comes before the render starts.
            }
            Thread.sleep(2000);
            final List<ProcessHandle> children = p.descendants().toList();
            p.destroy();
            assertTrue(p.waitFor(30, TimeUnit.SECONDS), "render did not end");
            for (final ProcessHandle child : children)
                assertTrue(child.onExit().get(10, TimeUnit.SECONDS) != null && !child.isAlive(), "its sandbox runs on");
        }

        try (Stream<Path> left = Files.list(tmp)) {
            assertEquals(List.of(), left.toList(), "temporary folders left behind");
        }
    }
}
