package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** --up and --rotate turn a model, and info guesses its up. */
@Tag("project")
class OrientationCommandTest {

    /** A square pyramid of height 2 standing on y = 0, and the same written z-up (y → z, z → −y), as CAD files are. */
    private static final String FACES = "f 1 2 3\nf 1 3 4\nf 1 5 2\nf 2 5 3\nf 3 5 4\nf 4 5 1\n";
    private static final String Y_UP = "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 0 2 0\n" + FACES;
    private static final String Z_UP = "v -1 1 0\nv 1 1 0\nv 1 -1 0\nv -1 -1 0\nv 0 0 2\n" + FACES;

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();

    private byte[] render(final String model, final String... options) throws IOException {
        final Path obj = Files.writeString(dir.resolve(model.hashCode() + ".obj"), model);
        final Path png = dir.resolve("out.png");
        final String[] args = new String[options.length + 9];
        System.arraycopy(new String[] { "--model", obj.toString(), "--width", "40", "--height", "30", "-o",
                png.toString(), "--quiet" }, 0, args, 0, 9);
        System.arraycopy(options, 0, args, 9, options.length);
        assertEquals(RenderCommand.OK, cli.run(args), cli.errors());
        return Files.readAllBytes(png);
    }

    @Test
    void render_fitUpZ_standsAZUpModelUpright() throws IOException {
        assertArrayEquals(render(Y_UP, "--fit"), render(Z_UP, "--fit", "--up", "z"));
    }

    @Test
    void render_withoutUp_leavesAZUpModelLying() throws IOException {
        assertFalse(Arrays.equals(render(Y_UP, "--fit"), render(Z_UP, "--fit")));
    }

    @Test
    void render_rotate_turnsAfterUp() throws IOException {
        // Stood up first, then turned about y: the upright model turned the same way.
        assertArrayEquals(render(Y_UP, "--fit", "--rotate", "0,45,0"), render(Z_UP, "--fit", "--up", "z", "--rotate",
                "0,45,0"));
    }

    @Test
    void render_rotateNotThreeAngles_exitsTwo() {
        assertEquals(RenderCommand.USAGE, cli.run("--rotate", "90,0", "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("option '--rotate' takes three angles in degrees, X,Y,Z (as 0,180,0), got '90,0'"),
                cli.errors());
    }

    @Test
    void render_upOfNoAxis_exitsTwoNamingTheAxes() {
        assertEquals(RenderCommand.USAGE, cli.run("--up", "w", "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("option '--up' takes x, y, z, -x, -y or -z, got 'w'"), cli.errors());
    }

    @Test
    void render_upWithASceneFile_exitsTwoNamingTheKey() throws IOException {
        final Path scene = SceneFiles.write(dir, SceneFiles.CAMERA + "objects: []\n");

        assertEquals(RenderCommand.USAGE, cli.run(scene.toString(), "--up", "z", "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("in a scene file give the mesh 'up: AXIS'"), cli.errors());
    }

    @Test
    void info_zUpModel_guessesZ() throws IOException {
        final Path obj = Files.writeString(dir.resolve("z.obj"), Z_UP);

        assertEquals(RenderCommand.OK, cli.run("info", obj.toString()), cli.errors());

        assertTrue(cli.out().contains("up: z, probably (a guess: it stands on a flat base at its lowest z"), cli.out());
        assertTrue(cli.out().contains("stand it upright with --up z"), cli.out());
    }

    @Test
    void sceneFile_meshUpZ_standsItUpright() throws IOException {
        Files.writeString(dir.resolve("y.obj"), Y_UP);
        Files.writeString(dir.resolve("z.obj"), Z_UP);
        final String body = "image: { width: 40, height: 30 }\n" + SceneFiles.CAMERA
                + "lights:\n  - { position: [-5, 5, -5] }\nobjects:\n  - { mesh: { file: %s, fit: 2 }, material: white }\n";
        final Path y = Files.writeString(dir.resolve("y.yaml"), String.format(body, "y.obj"));
        final Path z = Files.writeString(dir.resolve("z.yaml"), String.format(body, "z.obj, up: z"));

        assertEquals(RenderCommand.OK, cli.run(y.toString(), "-o", dir.resolve("y.png").toString(), "--quiet"));
        assertEquals(RenderCommand.OK, cli.run(z.toString(), "-o", dir.resolve("z.png").toString(), "--quiet"));

        assertArrayEquals(Files.readAllBytes(dir.resolve("y.png")), Files.readAllBytes(dir.resolve("z.png")));
    }
}
