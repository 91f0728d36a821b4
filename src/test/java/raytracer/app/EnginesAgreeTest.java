package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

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
import org.junit.jupiter.params.provider.MethodSource;

import raytracer.image.Png;

/**
 * The command line's default engine and {@code --engine course} write the same pictures: equal
 * pixels in PNG and equal float bits in PFM, for every scene the project ships, the course scene
 * with the bundled model and, when the course's data is beside the project, with the bunny.
 */
@Tag("project")
class EnginesAgreeTest {

    private static final Path BUNNY = Path.of("../shared/data/bunny.obj");

    @TempDir
    Path dir;

    static Stream<String> scenes() throws IOException {
        final List<String> scenes = new ArrayList<>();
        scenes.add("");
        try (Stream<Path> files = Files.list(Path.of("scenes"))) {
            files.filter(f -> f.toString().endsWith(".yaml")).sorted().forEach(f -> scenes.add(f.toString()));
        }
        scenes.add("--model " + BUNNY);
        return scenes.stream();
    }

    private void render(final String scene, final String engine, final Path output) {
        final List<String> args = new ArrayList<>();
        if (output.toString().endsWith(".pfm"))
            args.addAll(List.of("--format", "pfm"));
        for (final String word : scene.split(" "))
            if (!word.isEmpty())
                args.add(word);
        args.addAll(List.of("--width", "160", "--height", "120", "--quiet", "--engine", engine, "-o", output.toString()));
        final ByteArrayOutputStream err = new ByteArrayOutputStream();
        final int code = Cli.run(args.toArray(new String[0]), new PrintStream(new ByteArrayOutputStream()),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        assertEquals(RenderCommand.OK, code, err.toString(StandardCharsets.UTF_8));
    }

    @ParameterizedTest(name = "[{0}]")
    @MethodSource("scenes")
    void render_eachShippedScene_samePixelsAndFloatsInBothEngines(final String scene) throws IOException {
        assumeTrue(!scene.contains(BUNNY.toString()) || Files.isReadable(BUNNY),
                () -> EnginesAgreeTest.class.getSimpleName() + ": " + BUNNY + " is not there, so the bunny is not compared");
        final Path compiledPng = dir.resolve("compiled.png"), coursePng = dir.resolve("course.png");
        final Path compiledPfm = dir.resolve("compiled.pfm"), coursePfm = dir.resolve("course.pfm");

        render(scene, "compiled", compiledPng);
        render(scene, "course", coursePng);
        render(scene, "compiled", compiledPfm);
        render(scene, "course", coursePfm);

        assertArrayEquals(Png.read(coursePng, new int[2]), Png.read(compiledPng, new int[2]), "PNG pixels");
        assertArrayEquals(Files.readAllBytes(coursePfm), Files.readAllBytes(compiledPfm), "PFM bytes");
    }
}
