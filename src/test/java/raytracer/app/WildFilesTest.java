package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.image.Png;

/** Model files as they come from elsewhere, through the command line. */
@Tag("project")
class WildFilesTest {

    private static final String TETRAHEDRON = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();


    private Path file(final String name, final byte[] content) throws IOException {
        final Path f = dir.resolve(name);
        Files.write(f, content);
        return f;
    }

    private int[] render(final Path model) throws IOException {
        final Path png = dir.resolve(model.getFileName() + ".png");
        assertEquals(RenderCommand.OK, cli.run("--model", model.toString(), "--width", "40", "--height", "30", "-o",
                png.toString(), "--quiet"), cli.errors());
        return Png.read(png, new int[2]);
    }

    private void assertRejected(final String message, final String... args) {
        final Path png = dir.resolve("rejected.png");
        final String[] all = new String[args.length + 3];
        System.arraycopy(args, 0, all, 0, args.length);
        all[args.length] = "-o";
        all[args.length + 1] = png.toString();
        all[args.length + 2] = "--quiet";

        final int code = cli.run(all);

        final String errors = cli.errors();
        assertEquals(RenderCommand.USAGE, code, errors);
        // One line; a scene file's message also shows the file's line, with a caret under the place.
        assertEquals(message.contains(".yaml:") ? 3 : 1, errors.lines().count(), errors);
        assertTrue(errors.contains(message), errors);
        assertFalse(Files.exists(png), "nothing is written");
    }

    @Test
    void render_byteOrderMarkAndCarriageReturns_sameAsPlainText() throws IOException {
        final int[] plain = render(file("plain.obj", TETRAHEDRON.getBytes(StandardCharsets.US_ASCII)));
        final byte[] text = TETRAHEDRON.getBytes(StandardCharsets.US_ASCII);
        final byte[] marked = new byte[text.length + 3];
        marked[0] = (byte) 0xEF;
        marked[1] = (byte) 0xBB;
        marked[2] = (byte) 0xBF;
        System.arraycopy(text, 0, marked, 3, text.length);

        assertArrayEquals(plain, render(file("bom.obj", marked)), "byte-order mark");
        assertArrayEquals(plain, render(file("cr.obj", TETRAHEDRON.replace('\n', '\r').getBytes(StandardCharsets.US_ASCII))),
                "CR line ends");
        assertArrayEquals(plain, render(file("crlf.obj", TETRAHEDRON.replace("\n", "\r\n").getBytes(StandardCharsets.US_ASCII))),
                "CRLF line ends");
    }

    @Test
    void render_modelWithoutFaces_exitsTwo() throws IOException {
        final Path model = file("nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n".getBytes(StandardCharsets.US_ASCII));

        assertRejected("nofaces.obj: has no faces", "--model", model.toString());
    }

    @Test
    void render_junkAfterANumber_exitsTwoNamingTheLine() throws IOException {
        final Path model = file("qnan.obj", "v 0 0 0\nv 1 1.#QNAN 0\nv 0 1 0\nf 1 2 3\n".getBytes(StandardCharsets.US_ASCII));

        assertRejected("qnan.obj:2: \"1.#QNAN\" is not a number", "--model", model.toString());
    }

    @Test
    void render_courseEngineAndABrokenModel_namesTheFile() throws IOException {
        final Path model = file("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n".getBytes(StandardCharsets.US_ASCII));

        assertRejected("broken.obj:4: vertex index 7", "--model", model.toString(), "--engine", "course");
    }

    @Test
    void render_courseEngine_warnsOfFacesWithoutAreaNamingTheModel() throws IOException {
        final Path model = file("flat.obj", (TETRAHEDRON + "f 1 1 2\n").getBytes(StandardCharsets.US_ASCII));

        assertEquals(RenderCommand.OK, cli.run("--model", model.toString(), "--width", "16", "--height", "12", "--engine",
                "course", "-o", dir.resolve("flat.png").toString(), "--quiet"));

        assertEquals("raytracer: warning: " + model + ": skipped 1 face that has no area\n", cli.errors());
    }

    @Test
    void render_sceneWithTwoMeshesSkippingFaces_warnsOfEachByName() throws IOException {
        final Path a = file("a.obj", (TETRAHEDRON + "f 1 1 2\n").getBytes(StandardCharsets.US_ASCII));
        final Path b = file("b.obj", (TETRAHEDRON + "f 1 1 2\nf 2 2 3\n").getBytes(StandardCharsets.US_ASCII));
        final Path scene = file("two.yaml", ("image: { width: 8, height: 6 }\n" + SceneFiles.CAMERA + "objects:\n"
                + "  - { mesh: { file: a.obj }, material: white }\n  - { mesh: { file: b.obj }, material: white }\n")
                .getBytes(StandardCharsets.US_ASCII));

        assertEquals(RenderCommand.OK, cli.run(scene.toString(), "-o", dir.resolve("two.png").toString(), "--quiet"));

        assertEquals("raytracer: warning: " + a + ": skipped 1 face that has no area\nraytracer: warning: " + b
                + ": skipped 2 faces that have no area\n", cli.errors());
    }

    @Test
    void render_sceneWhoseMeshFileIsADirectory_exitsTwo() throws IOException {
        Files.createDirectory(dir.resolve("adir.obj"));
        final Path scene = file("dir.yaml", String.join("\n", "image: { width: 8, height: 6 }",
                "camera: { position: [0, 0, -5], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 40 }", "objects:",
                "  - { mesh: { file: adir.obj }, material: white }", "").getBytes(StandardCharsets.US_ASCII));

        assertRejected("dir.yaml:4:15: 'objects.mesh.file': the model file", scene.toString());
    }
}
