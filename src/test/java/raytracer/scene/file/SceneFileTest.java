package raytracer.scene.file;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

import raytracer.app.Cli;
import raytracer.app.RenderCommand;
import raytracer.core.Hit;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.pixels.Sampling;
import raytracer.pixels.StopRule;
import raytracer.sampling.SamplePattern;

@Tag("project")
class SceneFileTest {

    private static final String HEAD = "image: { width: 64, height: 48, supersample: 1 }\n"
            + "camera: { position: [0, 1, -5], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 50 }\n"
            + "lights:\n  - { position: [0, 5, -5] }\n";

    @TempDir
    Path dir;

    private Path write(final String yaml) throws Exception {
        final Path file = dir.resolve("scene.yaml");
        Files.writeString(file, yaml);
        return file;
    }

    private SceneFileException rejected(final String yaml) throws Exception {
        final Path file = write(yaml);
        return assertThrows(SceneFileException.class, () -> SceneFile.load(file, null));
    }

    /** The message's first line: the place and the problem, before the file's line and the caret. */
    private static String firstLine(final SceneFileException e) {
        return e.getMessage().lines().findFirst().orElseThrow();
    }

    @Test
    void load_tabIndentation_namesTheTabsLineAndColumn() throws Exception {
        final SceneFileException e = rejected(HEAD + "objects:\n\t- { sphere: { center: [0, 1, 0], radius: 1 } }\n");

        assertTrue(firstLine(e).contains("scene.yaml:6:1: not valid YAML: found character 'tab' that cannot start any "
                + "token"), e.getMessage());
        assertEquals(6, e.line());
    }

    @Test
    void load_syntaxError_showsTheLineWithACaretOnALineOfItsOwn() throws Exception {
        final SceneFileException e = rejected(HEAD + "objects:\n  - { sphere: { radius: 1 }, material: white\n"
                + "  - { sphere: { radius: 2 }, material: white }\n");

        assertEquals(List.of(e.getMessage().lines().findFirst().orElseThrow(), "  - { sphere: { radius: 2 }, material: white }",
                "    ^"), e.getMessage().lines().toList());
        assertTrue(firstLine(e).contains("scene.yaml:7:5: not valid YAML: expected ',' or '}', but got { (while parsing a "
                + "flow mapping that begins at line 6, column 5)"), e.getMessage());
    }

    @Test
    void load_errorOnAKey_putsTheCaretUnderItTabsKept() throws Exception {
        final SceneFileException e = rejected("image:\n  width: 64\n  heigth: 48\t# tall\n");

        assertEquals(List.of("  heigth: 48\t# tall", "  ^"), e.getMessage().lines().skip(1).toList());
        assertEquals(3, e.column());
    }

    @Test
    void load_misspeltKey_suggestsTheNearestKnownKey() throws Exception {
        final SceneFileException e = rejected(HEAD + "objects:\n  - { mesh: { generate: pebble, smoth: true }, "
                + "material: white }\n");

        assertTrue(firstLine(e).contains("'objects.mesh.smoth': is not a known key (did you mean smooth?); expected "),
                e.getMessage());
    }

    @Test
    void load_misspeltMaterialName_suggestsTheNearestName() throws Exception {
        final SceneFileException e = rejected(HEAD + "materials:\n  blue: { color: [0, 0, 1] }\nobjects:\n"
                + "  - { sphere: { center: [0, 0, 0], radius: 1 }, material: bleu }\n");

        assertTrue(firstLine(e).endsWith("'objects.material': no material is named 'bleu' (did you mean blue?)"),
                e.getMessage());
    }

    @Test
    void load_smallScene_buildsWhatItSays() throws Exception {
        final SceneFile.Loaded s = SceneFile.load(write(HEAD + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 },"
                + " material: { color: [1, 0, 0] } }\n"), null);

        assertEquals(64, s.width());
        assertEquals(48, s.height());
        assertEquals(1, s.objects());
        final Hit h = s.scene().hit(new Ray(new Point(0, 0, -5), Vec3.Z));
        assertEquals(4, h.getParameter(), 1e-5);
    }

    @Test
    void load_badYaml_namesTheLine() throws Exception {
        final SceneFileException e = rejected(HEAD + "objects: [ { sphere: \n");

        assertTrue(e.getMessage().contains("scene.yaml:") && e.getMessage().contains("not valid YAML"), e.getMessage());
    }

    @Test
    void load_unknownKey_namesLineAndKey() throws Exception {
        final SceneFileException e = rejected("image: { width: 64, heigth: 48 }\n");

        assertTrue(firstLine(e).endsWith("scene.yaml:1:21: 'image.heigth': is not a known key (did you mean height?); "
                + "expected background, height, max-error, min-samples, sampler, seed, supersample, width"), e.getMessage());
    }

    @Test
    void load_samplerAndSeed_areRead() throws Exception {
        final SceneFile.Loaded s = SceneFile.load(write(HEAD.replace("supersample: 1", "supersample: 1, sampler: sobol, seed: 7")
                + "objects: []\n"), null);

        assertEquals(new Sampling(SamplePattern.SOBOL, 7, StopRule.ALL), s.sampling());
    }

    @Test
    void load_noSampler_isTheCourseGrid() throws Exception {
        final SceneFile.Loaded s = SceneFile.load(write(HEAD + "objects: []\n"), null);

        assertEquals(Sampling.COURSE, s.sampling());
    }

    @Test
    void load_unknownSampler_namesLineKeyAndChoices() throws Exception {
        final SceneFileException e = rejected("image: { width: 64,\n  sampler: halton }\n");

        assertTrue(firstLine(e).endsWith("scene.yaml:2:3: 'image.sampler': should be course, jitter or sobol, found 'halton'"),
                e.getMessage());
    }

    @Test
    void load_missingField_namesIt() throws Exception {
        final SceneFileException e = rejected("image: { width: 64 }\ncamera: { lookAt: [0, 0, 0], fov: 40 }\nobjects: []\n");

        assertTrue(e.getMessage().contains("scene.yaml:2:9: 'camera.position': is missing"), e.getMessage());
    }

    @Test
    void load_wrongTypes_sayWhatWasFound() throws Exception {
        assertTrue(rejected("image: { width: wide }\n").getMessage().contains("'image.width': should be a number, found \"wide\""));
        assertTrue(rejected(HEAD + "objects:\n  - { sphere: { center: [0, 0], radius: 1 }, material: white }\n")
                .getMessage().contains("'objects.sphere.center': should be a list of 3 numbers"));
        assertTrue(rejected("image: { width: 6.5 }\n").getMessage().contains("should be a whole number"));
        assertTrue(rejected("image: { width: .inf }\n").getMessage().contains("'image.width': should be a plain decimal number"));
    }

    @Test
    void load_badNumbers_surfaceTheFactoriesMessages() throws Exception {
        final SceneFileException e = rejected(HEAD + "objects:\n  - { sphere: { center: [0, 0, 0], radius: -1 }, "
                + "material: white }\n");

        assertTrue(e.getMessage().contains("scene.yaml:6:15: 'objects.sphere': the sphere radius -1.0 is not positive"),
                e.getMessage());
        assertTrue(rejected(HEAD + "objects:\n  - { plane: { normal: [0, 1, 0], point: [0, 0, 0] },"
                + " material: { checkerboard: { a: black, b: white, scale: 0 } } }\n").getMessage()
                .contains("a checkerboard of scale 0.0 (zero within Constants.EPS) has no squares"));
    }

    @Test
    void load_missingModel_namesTheFile() throws Exception {
        final SceneFileException e = rejected(HEAD + "objects:\n  - { mesh: { file: nowhere.obj }, material: white }\n");

        assertTrue(e.getMessage().contains("'objects.mesh.file': the model file") && e.getMessage().contains("nowhere.obj"),
                e.getMessage());
    }

    @Test
    void load_brokenModel_namesBothFiles() throws Exception {
        Files.writeString(dir.resolve("broken.obj"), "v 0 0 0\nf 1 2 3\n");

        final Exception e = assertThrows(IllegalArgumentException.class, () -> SceneFile.load(
                write(HEAD + "objects:\n  - { mesh: { file: broken.obj }, material: white }\n"), null));

        assertTrue(e.getMessage().contains("scene.yaml:6") && e.getMessage().contains("broken.obj:2"), e.getMessage());
    }

    @Test
    void load_unknownMaterial_andSelfReference_areRejected() throws Exception {
        assertTrue(rejected(HEAD + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 }, material: chrome }\n")
                .getMessage().contains("no material is named 'chrome'"));
        assertTrue(rejected(HEAD + "materials:\n  loop: { phong: { inner: loop } }\n"
                + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 }, material: loop }\n").getMessage()
                .contains("refers to itself"));
    }

    @Test
    void load_modelOverride_replacesTheMarkedMesh() throws Exception {
        Files.writeString(dir.resolve("one.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        final Path scene = write(HEAD + "objects:\n  - { mesh: { generate: octahedron, levels: 2, model: true }, material: white }\n");

        assertEquals(128, SceneFile.load(scene, null).triangles());
        assertEquals(1, SceneFile.load(scene, dir.resolve("one.obj")).triangles());
    }

    @Test
    void render_courseYaml_isExactlyTheBuiltInCourseScene() throws Exception {
        final int[] fromFile = render(new String[] { "render", "scenes/course.yaml", "--width", "160", "--height", "120" });
        final int[] builtIn = render(new String[] { "--width", "160", "--height", "120" });

        org.junit.jupiter.api.Assertions.assertArrayEquals(builtIn, fromFile);
    }

    private int[] render(final String[] args) throws Exception {
        final Path png = dir.resolve("compare.png");
        final String[] all = java.util.Arrays.copyOf(args, args.length + 3);
        all[args.length] = "-o";
        all[args.length + 1] = png.toString();
        all[args.length + 2] = "--quiet";
        assertEquals(RenderCommand.OK, Cli.run(all, new PrintStream(new ByteArrayOutputStream()),
                new PrintStream(new ByteArrayOutputStream())));
        return raytracer.image.Png.read(png, new int[2]);
    }

    static Stream<org.junit.jupiter.params.provider.Arguments> brokenScenes() {
        return Stream.of(
                org.junit.jupiter.params.provider.Arguments.of("objects: [ { sphere: ", "not valid YAML"),
                org.junit.jupiter.params.provider.Arguments.of("image: { width: 64, heigth: 48 }",
                        "'image.heigth': is not a known key"),
                org.junit.jupiter.params.provider.Arguments.of(
                        "objects:\n  - { mesh: { file: nowhere.obj }, material: white }", "'objects.mesh.file': the model file"),
                org.junit.jupiter.params.provider.Arguments.of(
                        "objects:\n  - { sphere: { center: [0, 0, 0], radius: -1 }, material: white }",
                        "the sphere radius -1.0 is not positive"),
                org.junit.jupiter.params.provider.Arguments.of("image: { width: wide }", "'image.width': should be a number"));
    }

    @ParameterizedTest
    @MethodSource("brokenScenes")
    void render_brokenScene_exitsTwoWithTheMessage(final String body, final String message) throws Exception {
        // A body that brings its own image section replaces the head's.
        final String head = body.startsWith("image:") ? HEAD.replace("image: { width: 64, height: 48, supersample: 1 }\n", "")
                : HEAD;
        final Path scene = write(head + body + "\n");
        final ByteArrayOutputStream err = new ByteArrayOutputStream();

        final int code = Cli.run(new String[] { "render", scene.toString(), "-o", dir.resolve("x.png").toString() },
                new PrintStream(new ByteArrayOutputStream()), new PrintStream(err, true, StandardCharsets.UTF_8));

        assertEquals(RenderCommand.USAGE, code);
        // The message, then the file's line with a caret under the place.
        assertEquals(3, err.toString(StandardCharsets.UTF_8).lines().count(), err.toString(StandardCharsets.UTF_8));
        assertTrue(err.toString(StandardCharsets.UTF_8).contains(message), err.toString(StandardCharsets.UTF_8));
        assertTrue(!Files.exists(dir.resolve("x.png")));
    }

    /** The box of the only mesh of the scene (min x, y, z, max x, y, z). */
    private float[] meshBox(final String mesh) throws Exception {
        final SceneFile.Loaded s = SceneFile.load(write(HEAD + "objects:\n  - { mesh: " + mesh + ", material: { color: [1, 0, 0] } }\n"),
                null);
        final raytracer.geom.BBox box = ((raytracer.core.def.SimpleAccelerator) ((raytracer.core.def.StandardScene) s
                .scene()).getAccelerator()).getObjects().get(0).bbox();
        return new float[] { box.getMin().x(), box.getMin().y(), box.getMin().z(), box.getMax().x(), box.getMax().y(),
                box.getMax().z() };
    }

    @Test
    void load_meshFit_scalesToTheSideAndStandsOnTranslate() throws Exception {
        final float[] b = meshBox("{ generate: octahedron, levels: 0, fit: 4, translate: [1, 2, 3] }");

        assertEquals(4, b[3] - b[0], 1e-5);
        assertEquals(2, b[1], 1e-5);
        assertEquals(1, (b[0] + b[3]) / 2, 1e-5);
        assertEquals(3, (b[2] + b[5]) / 2, 1e-5);
    }

    @Test
    void load_meshScalePerAxisAndRotate_placeTheVertices() throws Exception {
        // The unit octahedron stretched 3 times along x, then turned 90 degrees about z: x becomes y.
        final float[] b = meshBox("{ generate: octahedron, levels: 0, scale: [3, 1, 1], rotate: [0, 0, 90] }");

        assertEquals(-1, b[0], 1e-5);
        assertEquals(1, b[3], 1e-5);
        assertEquals(-3, b[1], 1e-5);
        assertEquals(3, b[4], 1e-5);
    }

    @Test
    void load_badPlacements_nameKeyAndValue() throws Exception {
        final String mesh = HEAD + "objects:\n  - { mesh: { generate: octahedron, %s }, material: white }\n";
        assertTrue(rejected(String.format(mesh, "fit: 0")).getMessage().contains("'objects.mesh.fit': should be the size"));
        assertTrue(rejected(String.format(mesh, "scale: [1, 0, 1]")).getMessage().contains("flattens the mesh"));
        assertTrue(rejected(String.format(mesh, "smooth: 200")).getMessage().contains("a crease angle above 0"));
        assertTrue(rejected(String.format(mesh, "rotate: [1, 2]")).getMessage().contains("[x, y, z]"));
    }

    @Test
    void load_errorDrivenSampling_isReadFromTheImage() throws Exception {
        final SceneFile.Loaded s = SceneFile.load(write("image: { width: 64, height: 48, max-error: 3, min-samples: 16 }\n"
                + "camera: { position: [0, 1, -5], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 50 }\nobjects: []\n"), null);

        assertEquals(new StopRule.ErrorBelow(3, 16), s.sampling().stop());
        assertTrue(rejected("image: { min-samples: 16 }\n").getMessage().contains("only counts with max-error"));
    }

    @Test
    void load_colourOfTwoChannels_namesRGB() throws Exception {
        assertTrue(rejected("image: { background: [0, 1] }\n").getMessage().contains("should be a list of 3 numbers [r, g, b]"));
    }
}
