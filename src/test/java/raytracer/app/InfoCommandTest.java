package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code info}: what a scene holds. */
@Tag("project")
class InfoCommandTest {

    private static final String CAMERA = SceneFiles.CAMERA;

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();

    private Path scene(final String text) throws Exception {
        return SceneFiles.write(dir, text);
    }

    @Test
    void info_sceneWithoutImageSection_describesIt() throws Exception {
        final Path s = scene(CAMERA + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 }, material: white }\n");

        assertEquals(RenderCommand.OK, cli.run("info", s.toString()), cli.errors());
    }

    @Test
    void info_meshFile_countsVerticesFacesTrianglesAndSkippedFaces() throws Exception {
        Files.writeString(dir.resolve("quad.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 1 2\n");
        final Path s = scene(CAMERA + "objects:\n  - { mesh: { file: quad.obj }, material: white }\n"
                + "  - { plane: { normal: [0, 1, 0], point: [0, -1, 0] }, material: white }\n");

        assertEquals(RenderCommand.OK, cli.run("info", s.toString()), cli.errors());

        final String info = cli.out();
        assertTrue(info.contains("quad.obj: 4 vertices, 2 faces, 2 triangles, 1 face without area skipped"), info);
        assertTrue(info.contains("shapes: 2 triangles, 0 spheres, 1 plane"), info);
        assertTrue(info.contains("bounds of the finite shapes: (0.0, 0.0, 0.0) .. (1.0, 1.0, 0.0)"), info);
        assertTrue(info.contains("unbounded: 1 plane"), info);
        assertTrue(info.contains("bins around the camera: "), info);
    }
}
