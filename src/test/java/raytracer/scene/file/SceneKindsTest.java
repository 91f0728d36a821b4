package raytracer.scene.file;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;

import raytracer.compile.CompiledScene;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.image.Png;

/** Every registered kind of material, shape and generated mesh: documented, and rendered alike by both engines. */
@Tag("project")
class SceneKindsTest {

    private static final int W = 40, H = 30;

    @TempDir
    Path dir;

    @Test
    void kinds_haveKeysOfTheirOwn() {
        final List<String> keys = new ArrayList<>(SceneKinds.materialKeys());
        keys.addAll(SceneKinds.shapeKeys());

        assertEquals(keys.size(), new HashSet<>(keys).size(), keys.toString());
    }

    @Test
    void kinds_areInTheSceneFileReference() throws IOException {
        final String reference = Files.readString(Path.of("docs", "scenes.md"));
        final List<String> missing = new ArrayList<>();
        for (final String key : SceneKinds.materialKeys())
            if (!reference.contains(key + ":"))
                missing.add(key);
        for (final String key : SceneKinds.shapeKeys())
            if (!reference.contains(key + ":"))
                missing.add(key);

        assertEquals(List.of(), missing);
    }

    @Test
    void meshKeys_areInTheSceneFileReference() throws IOException {
        final String reference = Files.readString(Path.of("docs", "scenes.md"));

        assertEquals(List.of(), MeshShape.keys().stream().filter(k -> !reference.contains("`" + k + "`")
                && !reference.contains(k + ":")).toList());
    }

    @Test
    void generators_areInTheSceneFileReference() throws IOException {
        final String reference = Files.readString(Path.of("docs", "scenes.md"));

        assertEquals(List.of(), SceneKinds.GENERATORS.stream().map(MeshGenerator::name)
                .filter(n -> !reference.contains("`" + n + "`")).toList());
    }

    @TestFactory
    Stream<DynamicTest> everyGenerator_rendersTheSameOnBothEngines() {
        // Under Phong, which is lit, so that the mesh's shape shows.
        final String phong = SceneKinds.MATERIALS.stream().filter(m -> m.key().equals("phong")).findFirst().orElseThrow()
                .example();
        return SceneKinds.GENERATORS.stream().map(g -> DynamicTest.dynamicTest(g.name(),
                () -> bothEngines(g.name(), "mesh: { generate: " + g.name() + ", fit: 2, translate: [0, 0, 0] }", phong)));
    }

    /** Renders one object with both engines and compares every channel's bits. */
    private void bothEngines(final String name, final String shape, final String material) throws Exception {
        // The image the texture material's example names.
        Png.writeAtomically(new int[] { 0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF, 0x808080, 0x102030 }, 3, 2,
                dir.resolve("texture.png"));
        final Path file = dir.resolve(name + ".yaml");
        Files.writeString(file, "image: { width: " + W + ", height: " + H + ", supersample: 2 }\n"
                + "camera: { position: [0, 4, -10], lookAt: [0, 1, 0], up: [0, 1, 0], fov: 30 }\n"
                + "lights:\n  - { position: [-10, 10, -10] }\n"
                + "objects:\n  - { " + shape + ", material: " + material + " }\n");
        final Scene scene = SceneFile.load(file, null).scene();
        assertEquals(Set.of(), CompiledScene.uncompiled(scene), "the engine should trace it itself");
        final float[] compiled = new Renderer(scene, W, H, 2, Renderer.Engine.COMPILED).renderLinear(0, 0, W, H).call();
        final float[] course = new Renderer(scene, W, H, 2, Renderer.Engine.COURSE).renderLinear(0, 0, W, H).call();

        for (int i = 0; i < course.length; i++)
            assertEquals(Float.floatToRawIntBits(course[i]), Float.floatToRawIntBits(compiled[i]), "channel " + i);
        boolean seen = false;
        for (final float c : course)
            seen |= c != 0;
        assertTrue(seen, "the object is not in the picture");
    }

    @TestFactory
    Stream<DynamicTest> everyMaterialOnEveryShape_rendersTheSameOnBothEngines() {
        final List<DynamicTest> tests = new ArrayList<>();
        for (final MaterialKind material : SceneKinds.MATERIALS)
            for (final ShapeKind shape : SceneKinds.SHAPES)
                tests.add(DynamicTest.dynamicTest(material.key() + " on " + shape.key(),
                        () -> bothEngines(material.key() + "-" + shape.key(), shape.example(), material.example())));
        return tests.stream();
    }
}
