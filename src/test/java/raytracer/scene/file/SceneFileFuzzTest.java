package raytracer.scene.file;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.fail;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.obj.ObjSyntaxException;

/**
 * Seeded mutations of a valid scene file: each loads or is rejected with a {@link SceneFileException}
 * (or, for a broken model, an {@link ObjSyntaxException}) that names file and line; nothing else
 * escapes and nothing hangs. {@code -Dfuzz.cases=N} runs more than the 10,000 of the normal build.
 */
@Tag("project")
class SceneFileFuzzTest {

    private static final String SEED = "image: { width: 64, height: 48, supersample: 1, background: [0, 0, 0.1] }\n"
            + "camera: { position: [0, 4, -10], lookAt: [0, 0, 0], up: [0, 5, 0], distance: 3, width: 4, height: 3 }\n"
            + "lights:\n  - { position: [-10, 10, -10], color: [1, 1, 1] }\n"
            + "materials:\n  yellow: { color: [1, 1, 0] }\n  floor: { checkerboard: { a: black, b: white, scale: 2 } }\n"
            + "  blue: { phong: { inner: { color: [0, 0, 1] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.4, specular: 1.0,"
            + " shininess: 15 } }\n"
            + "accelerator: bvh\n"
            + "objects:\n  - { triangle: [[-3, 0.5, -1.5], [-1, 2.5, -1.5], [1, 0.5, -1.5]], material: yellow }\n"
            + "  - { plane: { normal: [0, 1, 0], point: [0, 0, 0] }, material: floor }\n"
            + "  - { plane: { points: [[0, 0, 4], [0, 1, 4], [1, 0, 4]] }, material: floor }\n"
            + "  - { sphere: { center: [0, 1, 0], radius: 1 }, material: blue }\n"
            + "  - { mesh: { generate: octahedron, levels: 1, scale: 2, translate: [-3, 0, 0] }, material: blue }\n"
            + "  - { group: { accelerator: list, objects: [ { sphere: { center: [1, 1, 1], radius: 0.5 }, material: yellow } ] } }\n";

    private static final String[] PIECES = { ":", "{", "}", "[", "]", ",", "-", " ", "\n", "  ", "#", "\"", "'", "0",
            "1e9", "-1", "nan", ".inf", "null", "true", "bvh", "list", "yellow", "blue", "floor", "sphere", "plane",
            "mesh", "group", "material", "radius", "levels: 9", "rings: 99999", "&a", "*a", "!!binary", "\t", "é" };

    @TempDir
    Path dir;

    @Test
    void load_mutatedScenes_eitherLoadOrAreRejectedWithAClearError() throws Exception {
        final int cases = Integer.getInteger("fuzz.cases", 10_000);
        final SplittableRandom random = new SplittableRandom(1213);
        final Path file = dir.resolve("scene.yaml");
        assertTimeoutPreemptively(Duration.ofSeconds(Math.max(120, cases / 50)), () -> {
            for (int i = 0; i < cases; i++) {
                final StringBuilder b = new StringBuilder(SEED);
                for (int e = 1 + random.nextInt(4); e > 0; e--) {
                    final int at = random.nextInt(b.length() + 1);
                    switch (random.nextInt(3)) {
                        case 0 -> b.insert(at, PIECES[random.nextInt(PIECES.length)]);
                        case 1 -> b.delete(at, Math.min(b.length(), at + 1 + random.nextInt(6)));
                        default -> {
                            if (at < b.length())
                                b.setCharAt(at, (char) (32 + random.nextInt(95)));
                        }
                    }
                }
                Files.writeString(file, b);
                final long start = System.nanoTime();
                try {
                    SceneFile.load(file, null);
                } catch (final SceneFileException | ObjSyntaxException expected) {
                    if (!expected.getMessage().contains("scene.yaml:"))
                        fail("case " + i + ": message without the file: " + expected.getMessage());
                } catch (final RuntimeException | Error e) {
                    throw new AssertionError("case " + i + " threw " + e + " for:\n" + b, e);
                }
                if (System.nanoTime() - start > 2_000_000_000L)
                    fail("case " + i + " took more than two seconds:\n" + b);
            }
        });
    }
}
