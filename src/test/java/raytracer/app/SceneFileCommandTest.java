package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.image.Png;

/** Scene files given to {@code render}: mistakes named by file, line and key; the command line's options over the file's. */
@Tag("project")
class SceneFileCommandTest {

    private static final String CAMERA = SceneFiles.CAMERA;

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();

    private Path scene(final String text) throws Exception {
        return SceneFiles.write(dir, text);
    }

    @Test
    void run_cameraAtItsLookAtPoint_exitsTwoNamingTheKey() throws Exception {
        final Path s = scene("camera: { position: [1, 2, 3], lookAt: [1, 2, 3], fov: 40 }\nobjects: []\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("'camera.lookAt'"), cli.errors());
    }

    @Test
    void run_upAlongTheView_exitsTwoNamingTheKey() throws Exception {
        final Path s = scene("camera: { position: [0, 0, -5], lookAt: [0, 0, 0], up: [0, 0, 2], fov: 40 }\nobjects: []\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("'camera.up'"), cli.errors());
    }

    @Test
    void run_modelForASceneWithoutModelMesh_warns() throws Exception {
        final Path s = scene(CAMERA + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 }, material: white }\n");
        final Path model = Files.writeString(dir.resolve("m.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");

        assertEquals(RenderCommand.OK, cli.run(s.toString(), "--model", model.toString(), "--width", "8", "--height", "6",
                "-o", dir.resolve("w.png").toString(), "--quiet"), cli.errors());

        assertTrue(cli.errors().contains("warning:") && cli.errors().contains("is not used"), cli.errors());
    }

    @Test
    void run_yamlAlias_isRefusedNamingIt() throws Exception {
        final Path s = scene(CAMERA + "materials:\n  red: &r { color: [1, 0, 0] }\n"
                + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 }, material: *r }\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("the alias *r"), cli.errors());
    }

    @Test
    void run_twoYamlDocuments_isAnError() throws Exception {
        final Path s = scene(CAMERA + "objects: []\n---\n" + CAMERA + "objects: []\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("more than one YAML document"), cli.errors());
    }

    @Test
    void run_meshWithFileAndGenerator_isAnError() throws Exception {
        final Path s = scene(CAMERA + "objects:\n  - { mesh: { file: a.obj, generate: pebble } }\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("'objects.mesh.generate': a mesh is read from a file or generated, not both"),
                cli.errors());
    }

    @Test
    void run_smoothOptionOnASceneThatSaysSmooth_overridesIt() throws Exception {
        final Path flat = dir.resolve("flat.png"), optioned = dir.resolve("optioned.png");
        final String mesh = "  - { mesh: { generate: octahedron, levels: 2, smooth: %s }, material: { phong: { inner: white } } }\n";
        final Path smoothScene = Files.writeString(dir.resolve("smooth.yaml"),
                CAMERA + "lights: [ { position: [-3, 4, -5] } ]\nobjects:\n" + String.format(mesh, "true"));
        final Path flatScene = Files.writeString(dir.resolve("flat.yaml"),
                CAMERA + "lights: [ { position: [-3, 4, -5] } ]\nobjects:\n" + String.format(mesh, "false"));

        assertEquals(RenderCommand.OK, cli.run(smoothScene.toString(), "--no-smooth", "--width", "16", "--height", "12", "-o",
                optioned.toString(), "--quiet"), cli.errors());
        assertEquals(RenderCommand.OK, cli.run(flatScene.toString(), "--width", "16", "--height", "12", "-o", flat.toString(),
                "--quiet"), cli.errors());

        assertArrayEquals(Png.read(flat, new int[2]), Png.read(optioned, new int[2]));
    }

    @Test
    void run_misspeltRequiredKey_isNamedWhereItStands() throws Exception {
        final Path s = scene("camra: { position: [0, 0, -5], lookAt: [0, 0, 0], fov: 40 }\nobjects: []\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("scene.yaml:1:1: 'camra': is not a known key (did you mean camera?)"), cli.errors());
    }

    @Test
    void run_misspeltObjectType_isNamed() throws Exception {
        final Path s = scene(CAMERA + "objects:\n  - { sphre: { center: [0, 0, 0], radius: 1 } }\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("'objects.sphre': is not a known key"), cli.errors());
    }

    @Test
    void run_materialOfTwoKinds_namesBoth() throws Exception {
        final Path s = scene(CAMERA + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 },"
                + " material: { color: [1, 0, 0], phong: { inner: white } } }\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("scene.yaml:3:59: 'objects.material': a material needs exactly one of color,"
                + " checkerboard, phong, texture; found color, phong"), cli.errors());
    }

    @Test
    void run_materialOfNoKind_saysWhichThereAre() throws Exception {
        final Path s = scene(CAMERA + "materials:\n  empty: {}\n"
                + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 }, material: empty }\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("'materials.empty': a material needs exactly one of color, checkerboard,"
                + " phong, texture; found none"), cli.errors());
    }

    @Test
    void run_objectOfTwoShapes_namesBoth() throws Exception {
        final Path s = scene(CAMERA + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 },"
                + " plane: { normal: [0, 1, 0], point: [0, 0, 0] }, material: white }\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("an object needs exactly one of sphere, plane, triangle, mesh, group; found"
                + " sphere, plane"), cli.errors());
    }

    @Test
    void run_generatorKeyBesideAFile_isNamed() throws Exception {
        Files.writeString(dir.resolve("t.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        final Path s = scene(CAMERA + "objects:\n  - { mesh: { file: t.obj, rings: 20 }, material: white }\n");

        assertEquals(RenderCommand.USAGE, cli.run(s.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("'objects.mesh.rings'"), cli.errors());
    }
}
