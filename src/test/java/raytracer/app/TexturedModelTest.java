package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.image.Png;
import raytracer.scene.TexturedQuad;

/** A model's own colours from its MTL file and textures, in pictures whose pixels are known beforehand. */
@Tag("project")
class TexturedModelTest {

    private static final int SIDE = 8;

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();

    /** The scene of the quad (as material says: the model's own where it is empty), rendered by engine. */
    private int[] render(final String material, final String engine, final String output) throws IOException {
        final Path scene = Files.writeString(dir.resolve("quad.yaml"), "image: { width: " + SIDE + ", height: " + SIDE
                + ", supersample: 1 }\n" + TexturedQuad.CAMERA + "lights:\n  - { position: [0, 0, -5] }\nobjects:\n  - { mesh: { file: quad.obj }" + material
                + " }\n");
        final Path out = dir.resolve(output);
        assertEquals(RenderCommand.OK, cli.run(scene.toString(), "-o", out.toString(), "--engine", engine, "--quiet"),
                cli.errors());
        return output.endsWith(".png") ? Png.read(out, new int[2]) : null;
    }

    /**
     * Every pixel whose sample lies above the square's diagonal has upper, every one below it lower.
     * At supersample 1 the course's grid samples pixel (x, y) at ((x − ½) / side, (y − ½) / side) of the
     * picture, so the diagonal's samples are those with x + y = side + 1.
     */
    private static void assertHalves(final int upper, final int lower, final int[] rgb) {
        for (int y = 0; y < SIDE; y++)
            for (int x = 0; x < SIDE; x++)
                if (x + y != SIDE + 1)
                    assertEquals(Integer.toHexString(x + y < SIDE + 1 ? upper : lower),
                            Integer.toHexString(rgb[y * SIDE + x]), "pixel (" + x + ", " + y + ")");
    }

    @Test
    void render_meshWithItsMtl_showsEachFacesMaterialAndItsTexel() throws IOException {
        TexturedQuad.withMaterials(dir);

        assertHalves(TexturedQuad.RED, TexturedQuad.BLUE, render("", "compiled", "quad.png"));
    }

    @Test
    void render_meshWithItsMtl_sameBitsOnBothEngines() throws IOException {
        TexturedQuad.withMaterials(dir);

        render("", "compiled", "compiled.pfm");
        render("", "course", "course.pfm");

        assertArrayEquals(Files.readAllBytes(dir.resolve("compiled.pfm")), Files.readAllBytes(dir.resolve("course.pfm")));
    }

    @Test
    void render_sceneMaterial_replacesTheMtls() throws IOException {
        TexturedQuad.withMaterials(dir);

        assertHalves(0x00FF00, 0x00FF00, render(", material: { color: [0, 1, 0] }", "course", "quad.png"));
    }

    @Test
    void render_textureMaterialOnAModelWithVt_showsTheTexelsItsFacesPointTo() throws IOException {
        TexturedQuad.model(dir);
        TexturedQuad.image(dir);

        assertHalves(TexturedQuad.RED, TexturedQuad.WHITE,
                render(", material: { texture: { file: quad.png } }", "compiled", "quad.png"));
    }

    @Test
    void render_missingMtl_warnsNamingItAndRendersTheDefaultColour() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.delete(dir.resolve("quad.mtl"));

        final int[] rgb = render("", "compiled", "quad.png");

        assertTrue(cli.errors().contains("raytracer: warning: " + obj + ":1: the material library " + dir.resolve("quad.mtl")
                + " does not exist; the model renders in the default colour"), cli.errors());
        assertTrue((rgb[0] >> 8 & 0xFF) > 4 * (rgb[0] >> 16 & 0xFF), "the course's green: " + Integer.toHexString(rgb[0]));
    }

    @Test
    void render_modelWithAMissingTexture_warnsNamingIt() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.delete(dir.resolve("quad.png"));

        assertEquals(RenderCommand.OK, cli.run("--model", obj.toString(), "--fit", "--width", "16", "--height", "12",
                "-o", dir.resolve("x.png").toString(), "--quiet"), cli.errors());

        assertTrue(cli.errors().contains("raytracer: warning: " + dir.resolve("quad.mtl") + ":3: the texture quad.png of "
                + "material 'textured' does not exist; the material renders in the default colour"), cli.errors());
    }

    @Test
    void render_sceneMeshWithoutMaterialsOfItsOwn_needsOne() throws IOException {
        TexturedQuad.model(dir);
        final Path scene = Files.writeString(dir.resolve("quad.yaml"), TexturedQuad.CAMERA
                + "objects:\n  - { mesh: { file: quad.obj } }\n");

        assertEquals(RenderCommand.USAGE, cli.run(scene.toString(), "-o", dir.resolve("x.png").toString()));

        assertTrue(cli.errors().contains("'objects.material': is missing"), cli.errors());
    }

    @Test
    void render_modelWithItsMtlInTheCourseScene_sameBitsOnBothEngines() throws IOException {
        // The course engine holds the model as the course does, an object per triangle in a course BVH.
        final Path obj = TexturedQuad.withMaterials(dir);
        for (final String engine : new String[] { "compiled", "course" })
            assertEquals(RenderCommand.OK, cli.run("--model", obj.toString(), "--fit", "--rotate", "-60,20,0", "--width",
                    "48", "--height", "36", "--engine", engine, "-o", dir.resolve(engine + ".pfm").toString(), "--quiet"),
                    cli.errors());

        assertArrayEquals(Files.readAllBytes(dir.resolve("compiled.pfm")), Files.readAllBytes(dir.resolve("course.pfm")));
    }
}
