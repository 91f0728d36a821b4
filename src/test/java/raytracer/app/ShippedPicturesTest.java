package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

import raytracer.image.Png;

/**
 * Every picture the project ships is what its documented command renders today, to the pixel: the
 * README's picture of the course scene, and each gallery picture of a scene in scenes/. (The one
 * exception, docs/gallery/terminator-before.png, shows a render with the terminator offset turned
 * off, which no command does.)
 */
@Tag("project")
class ShippedPicturesTest {

    @TempDir
    Path dir;

    /** Each picture with the scene it shows ("" for the built-in course scene). */
    static Stream<Arguments> pictures() throws IOException {
        final List<Arguments> cases = new ArrayList<>();
        cases.add(Arguments.of("reference/course-pebble-640x480.png", ""));
        try (Stream<Path> files = Files.list(Path.of("docs", "gallery"))) {
            files.map(f -> f.getFileName().toString()).filter(n -> n.endsWith(".png")).sorted().forEach(n -> {
                final Path scene = Path.of("scenes", n.replace(".png", ".yaml"));
                if (Files.exists(scene))
                    cases.add(Arguments.of("docs/gallery/" + n, scene.toString()));
            });
        }
        return cases.stream();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("pictures")
    void render_documentedCommand_equalsTheShippedPicture(final String picture, final String scene)
            throws IOException {
        final Path png = dir.resolve("now.png");
        final List<String> args = new ArrayList<>(scene.isEmpty() ? List.of() : List.of(scene));
        args.addAll(List.of("-o", png.toString(), "--quiet"));
        final ByteArrayOutputStream err = new ByteArrayOutputStream();

        final int code = Cli.run(args.toArray(new String[0]), new PrintStream(new ByteArrayOutputStream()),
                new PrintStream(err, true, StandardCharsets.UTF_8));

        assertEquals(RenderCommand.OK, code, err.toString(StandardCharsets.UTF_8));
        assertArrayEquals(Png.read(Path.of(picture), new int[2]), Png.read(png, new int[2]), picture);
    }
}
