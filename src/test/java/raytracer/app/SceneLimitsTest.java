package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** A scene file is held to the command line's limits, before any work, naming the key. */
@Tag("project")
class SceneLimitsTest {

    private static final String CAMERA = SceneFiles.CAMERA;
    private static final String SCENE = CAMERA + "objects:\n  - { sphere: { center: [0, 0, 0], radius: 1 }, material: white }\n";

    @TempDir
    Path dir;

    static Stream<Arguments> tooMuch() {
        return Stream.of(
                Arguments.of("image: { width: 64, height: 48, supersample: 1000 }\n" + SCENE,
                        "'image.supersample': should be between 1 and 64"),
                Arguments.of("image: { width: 32768, height: 32768, supersample: 64 }\n" + SCENE,
                        "'image': the image 32768x32768 at supersample 64 needs"),
                Arguments.of("image: { width: 40000, height: 48 }\n" + SCENE, "'image.width': should be between 1 and 32768"),
                Arguments.of("image: { width: 64, height: 48 }\n" + CAMERA
                        + "objects:\n  - { mesh: { generate: bumpy-ball, rings: 4096, segments: 4096 } }\n",
                        "'objects.mesh.segments': 4096 rings of 4096 segments make 33554432 triangles"));
    }

    @ParameterizedTest
    @MethodSource("tooMuch")
    void render_sceneBeyondTheLimits_exitsTwoNamingTheKey(final String text, final String message) throws Exception {
        final Path scene = Files.writeString(dir.resolve("limits.yaml"), text);
        final Path png = dir.resolve("out.png");
        final ByteArrayOutputStream err = new ByteArrayOutputStream();

        final int code = Cli.run(new String[] { scene.toString(), "-o", png.toString(), "--quiet" },
                new PrintStream(new ByteArrayOutputStream()), new PrintStream(err, true, StandardCharsets.UTF_8));

        final String errors = err.toString(StandardCharsets.UTF_8);
        assertEquals(RenderCommand.USAGE, code, errors);
        // The message, then the file's line with a caret under the place.
        assertEquals(3, errors.lines().count(), errors);
        assertTrue(errors.contains(message), errors);
        assertFalse(Files.exists(png));
    }
}
