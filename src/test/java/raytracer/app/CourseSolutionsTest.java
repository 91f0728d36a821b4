package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.check.Fixtures;
import raytracer.image.ImageDiff;
import raytracer.image.Png;

/**
 * A course solution written the way students write theirs (src/test/resources/solutions: LazyHitTest
 * shapes with the course's lifted getPoint, a Phong that starts its shadow rays at hit.getPoint(), a
 * Scanner OBJ reader, a BVH of each edition), compiled against the project and put before it on the
 * class path, as a student runs it: its classes, not the project's, must render the course scene, and
 * its picture must be the course's.
 */
@Tag("project")
class CourseSolutionsTest {

    private static final int W = 160, H = 120;

    @TempDir
    static Path dir;
    private static int[] projects;

    /** The project's own picture of the course scene at W × H. */
    @BeforeAll
    static void renderTheProjectsOwn() throws Exception {
        final CliRun cli = new CliRun();
        final Path out = dir.resolve("project.png");
        assertEquals(RenderCommand.OK, cli.run(size("-o", out.toString(), "--quiet")), cli.errors());
        projects = Png.read(out, new int[2]);
    }

    private static String[] size(final String... args) {
        final List<String> all = new ArrayList<>(List.of("--width", Integer.toString(W), "--height", Integer.toString(H)));
        all.addAll(List.of(args));
        return all.toArray(new String[0]);
    }

    /** Main run in a JVM of its own with the classes before the project's, as `java -cp classes:raytracer.jar` does. */
    private static Run main(final Path classes, final String... args) throws IOException, InterruptedException {
        final List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", classes + File.pathSeparator + System.getProperty("java.class.path"), "raytracer.core.def.Main"));
        command.addAll(List.of(args));
        final Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        final String output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "Main did not end");
        return new Run(p.exitValue(), output);
    }

    private record Run(int code, String output) {
    }

    private static ImageDiff rendered(final Path classes, final String name) throws Exception {
        final Path out = dir.resolve(name + ".png");
        final Run run = main(classes, size("-o", out.toString()));
        assertEquals(RenderCommand.OK, run.code(), run.output());
        assertTrue(run.output().contains("with the class path's own GeomFactory, Plane, Sphere, ShaderFactory, "
                + "CheckerBoard, Phong, OBJReader, BVH"), run.output());
        return ImageDiff.of(Png.read(out, new int[2]), projects);
    }

    @Test
    void render_textbookSolution_isTheCoursePictureWithoutAcne() throws Exception {
        final ImageDiff diff = rendered(Fixtures.solution(dir.resolve("textbook"), false), "textbook");

        // Shadow rays from the course's lifted getPoint() and the EPS rule: no acne, the project's picture.
        assertTrue(diff.rmse() <= 0.5, "RMSE " + diff.rmse());
        assertTrue(diff.fractionOver(8) <= 0.001, "off by more than 8: " + diff.fractionOver(8));
    }

    @Test
    void render_solutionOfThe2015Edition_compilesAndRenders() throws Exception {
        final ImageDiff diff = rendered(Fixtures.solution(dir.resolve("textbook-2015"), true), "textbook-2015");

        assertTrue(diff.rmse() <= 0.5, "RMSE " + diff.rmse());
    }

    @Test
    void render_planeIgnoringTheRange_doesNotPaintTheFloorOverTheTriangle() throws Exception {
        // The SimpleAccelerator keeps a hit only nearer than the best so far, whatever the plane says.
        final ImageDiff diff = rendered(Fixtures.solution(dir.resolve("any-range"), false, Fixtures.PLANE_IGNORING_RANGE),
                "any-range");

        assertTrue(diff.rmse() <= 0.5, "RMSE " + diff.rmse());
    }

    @Test
    void render_bvhWhoseHitThrows_failsNamingTheException() throws Exception {
        final Path classes = Fixtures.solution(dir.resolve("throwing"), false, Fixtures.THROWING_BVH_HIT);

        final Run run = main(classes, size("-o", dir.resolve("throwing.png").toString()));

        assertEquals(RenderCommand.FAILED, run.code(), run.output());
        assertTrue(run.output().contains("UnsupportedOperationException"), run.output());
        assertTrue(!dir.resolve("throwing.png").toFile().exists(), "a picture was written");
    }

    @Test
    void check_textbookSolution_passesWhatTheCourseAsks() throws Exception {
        final CliRun cli = new CliRun();

        final int code = cli.run("check", "--impl", Fixtures.solution(dir.resolve("checked"), true).toString(),
                "--sections", "api,behaviour,fidelity", "--timeout", "20");

        assertEquals(0, code, cli.out() + cli.errors());
        assertTrue(cli.out().contains("BVH of the 2015–2021 edition"), cli.out());
        assertTrue(cli.out().matches("(?s).*check: the course 21 passed, 0 failed; beyond it [0-9]+ passed.*"), cli.out());
    }

    /** A course project as later editions and Eclipse keep it: everything under src/, a framework copy, obj/bunny.obj. */
    private static Path project(final String name, final String... sources) throws IOException {
        final Path project = dir.resolve(name);
        Fixtures.solutionSources(project.resolve("src"), false, sources);
        Files.createDirectories(project.resolve("src/raytracer/math"));
        Files.writeString(project.resolve("src/raytracer/math/Constants.java"), """
                package raytracer.math;

                public class Constants {
                    public static final float EPS = 0.00001f;
                }
                """);
        Files.createDirectories(project.resolve("obj"));
        Files.copy(Path.of("scenes", "pebble.obj"), project.resolve("obj/bunny.obj"));
        return project;
    }

    @Test
    void check_projectFolder_compilesItsSourcesUsesItsModelAndKeepsThePictures() throws Exception {
        final Path project = project("project");
        final Path pictures = dir.resolve("pictures");
        final CliRun cli = new CliRun();

        final int code = cli.run("check", project.toString(), "--sections", "api,fidelity", "--out", pictures.toString(),
                "--timeout", "60");

        assertEquals(0, code, cli.out() + cli.errors());
        assertTrue(cli.out().contains("its copies of 1 framework classes are left out, the tool's are used: Constants"),
                cli.out());
        assertTrue(cli.out().contains("model: " + project.resolve("obj/bunny.obj")), cli.out());
        assertTrue(cli.out().contains("course-scene        pass"), cli.out());
        for (final String picture : List.of("yours.png", "expected.png", "difference.png"))
            assertTrue(Files.isRegularFile(pictures.resolve(picture)), picture);
    }

    @Test
    void check_sourcesThatDoNotCompile_nameFileAndLine() throws Exception {
        final Path project = project("broken", """
                package raytracer.geom;

                class Plane {
                    int broken = "text";
                }
                """);
        final CliRun cli = new CliRun();

        final int code = cli.run("check", project.toString(), "--sections", "api");

        assertEquals(RenderCommand.FAILED, code, cli.out() + cli.errors());
        assertTrue(cli.out().contains("\nsrc/raytracer/geom/Plane.java:4:18: error: incompatible types: java.lang.String "
                + "cannot be converted to int\n        int broken = \"text\";\n                     ^\n"), cli.out());
        assertTrue(cli.out().matches("(?s).*raytracer.geom +FAIL +[^\n]*GeomFactory did not compile: .*"), cli.out());
    }

    @Test
    void render_implGivenAsSources_rendersWithThemAndTheProjectsModel() throws Exception {
        final Path project = project("rendered");
        final Path out = dir.resolve("rendered.png");
        final CliRun cli = new CliRun();

        final int code = cli.run(size("--impl", project.toString(), "-o", out.toString()));

        assertEquals(RenderCommand.OK, code, cli.out() + cli.errors());
        assertTrue(cli.out().contains("course scene with " + project.resolve("obj/bunny.obj")), cli.out());
        assertTrue(cli.out().contains("class path's own GeomFactory"), cli.out());
        assertTrue(ImageDiff.of(Png.read(out, new int[2]), projects).rmse() <= 0.5);
    }

    @Test
    void check_jsonToStandardOutput_printsTheJsonAlone() throws Exception {
        final CliRun cli = new CliRun();

        assertEquals(0, cli.run("check", "--sections", "api", "--json", "-"), cli.errors());

        final JsonNode json = new ObjectMapper().readTree(cli.out());
        assertEquals(5, json.get("checks").size());
        assertEquals("course", json.get("checks").get(0).get("basis").asText());
    }
}
