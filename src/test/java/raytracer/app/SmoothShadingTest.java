package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.image.Png;
import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;
import raytracer.obj.ObjWriter;

/** Meshes shaded smooth: from the file's normals, computed ones, or flat, through scene files and the command line. */
@Tag("project")
class SmoothShadingTest {

    @TempDir
    Path dir;

    private static final String MATERIAL = "material: { phong: { inner: { color: [0.9, 0.75, 0.55] }, "
            + "ambient: [0.04, 0.04, 0.04], diffuse: 0.9, specular: 0.3, shininess: 20 } }";

    private int[] render(final String object, final String... options) throws IOException {
        final Path scene = Files.writeString(dir.resolve("scene.yaml"), String.join("\n",
                "image: { width: 64, height: 64, supersample: 2 }",
                "camera: { position: [0, 0.5, -4], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 36 }",
                "lights: [ { position: [-3, 5, -4] } ]", "objects:", "  - { " + object + ", " + MATERIAL + " }", ""));
        final Path png = dir.resolve("out.png");
        final String[] args = Arrays.copyOf(new String[] { scene.toString(), "-o", png.toString(), "--quiet" },
                4 + options.length);
        System.arraycopy(options, 0, args, 4, options.length);
        final ByteArrayOutputStream err = new ByteArrayOutputStream();
        assertEquals(RenderCommand.OK, Cli.run(args, new PrintStream(new ByteArrayOutputStream()),
                new PrintStream(err, true, StandardCharsets.UTF_8)), err.toString(StandardCharsets.UTF_8));
        return Png.read(png, new int[2]);
    }

    /** The RMSE between a and b over the pixels where every one of the pictures shows the surface (not black). */
    private static double rmseWhereAllHit(final int[] a, final int[] b, final int[]... others) {
        double sum = 0;
        int n = 0;
        for (int i = 0; i < a.length; i++) {
            boolean all = a[i] != 0 && b[i] != 0;
            for (final int[] o : others)
                all &= o[i] != 0;
            if (!all)
                continue;
            n++;
            for (int s = 0; s < 24; s += 8) {
                final int d = (a[i] >> s & 255) - (b[i] >> s & 255);
                sum += d * d;
            }
        }
        return Math.sqrt(sum / (3.0 * n));
    }

    private Path obj(final String name, final TriangleMesh mesh) throws IOException {
        final Path file = dir.resolve(name);
        try (Writer w = Files.newBufferedWriter(file)) {
            ObjWriter.write(mesh, "raytracer test: " + name, w);
        }
        return file;
    }

    @Test
    void render_tessellatedSphereSmooth_comesMuchCloserToTheSphereThanFaceted() throws IOException {
        final int[] sphere = render("sphere: { center: [0, 0, 0], radius: 1 }");
        final int[] faceted = render("mesh: { generate: octahedron, levels: 4, smooth: false }");
        final int[] smooth = render("mesh: { generate: octahedron, levels: 4, smooth: true }");

        // Over the surface they share: the inscribed mesh's silhouette is the same in both shadings.
        final double flatError = rmseWhereAllHit(faceted, sphere, smooth), smoothError = rmseWhereAllHit(smooth, sphere, faceted);

        assertTrue(smoothError < 0.5 * flatError, "smooth " + smoothError + " against faceted " + flatError);
    }

    @Test
    void render_fileWithNormals_isSmoothByDefaultAndFlatWithNoSmooth() throws IOException {
        final TriangleMesh ball = SubdividedOctahedron.generate(2, d -> 1);
        final Path withNormals = obj("normals.obj", ball.smooth()), without = obj("plain.obj", ball);

        final int[] byDefault = render("mesh: { file: normals.obj }");

        assertArrayEquals(render("mesh: { file: plain.obj, smooth: true }"), byDefault, "the file's normals are used");
        assertArrayEquals(render("mesh: { file: plain.obj }"), render("mesh: { file: normals.obj }", "--no-smooth"),
                "--no-smooth shades flat");
        assertFalse(Arrays.equals(byDefault, render("mesh: { file: plain.obj }")), "smooth differs from flat");
        assertTrue(Files.exists(withNormals) && Files.exists(without));
    }

    @Test
    void render_smoothOption_shadesAFileWithoutNormalsSmooth() throws IOException {
        obj("plain.obj", SubdividedOctahedron.generate(2, d -> 1));

        assertArrayEquals(render("mesh: { file: plain.obj, smooth: true }"), render("mesh: { file: plain.obj }", "--smooth"));
    }

    @Test
    void render_smoothModel_sameInBothEngines() throws IOException {
        obj("normals.obj", SubdividedOctahedron.generate(2, d -> 1).smooth());

        assertArrayEquals(render("mesh: { file: normals.obj }", "--engine", "course"), render("mesh: { file: normals.obj }"));
    }
}
