package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.image.Png;
import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;
import raytracer.obj.ObjWriter;

/**
 * A model renders lit whichever way its faces are wound, because meshes read by the command line
 * and scene files are seen from both sides; {@code two-sided: false} gives the course's one-sided
 * look, where faces wound the other way show only ambient light.
 */
@Tag("project")
class WindingTest {

    @TempDir
    Path dir;

    /** A closed mesh, its faces as generated, all reversed, or every other one reversed. */
    private static TriangleMesh wound(final TriangleMesh mesh, final int reverseEvery) {
        final float[] v = new float[3 * mesh.vertexCount()];
        for (int i = 0; i < mesh.vertexCount(); i++)
            for (int k = 0; k < 3; k++)
                v[3 * i + k] = mesh.coordinate(i, k);
        final int[] t = new int[3 * mesh.triangleCount()];
        for (int i = 0; i < mesh.triangleCount(); i++) {
            final boolean reverse = reverseEvery > 0 && i % reverseEvery == 0;
            t[3 * i] = mesh.corner(i, 0);
            t[3 * i + 1] = mesh.corner(i, reverse ? 2 : 1);
            t[3 * i + 2] = mesh.corner(i, reverse ? 1 : 2);
        }
        return new TriangleMesh(v, t);
    }

    private int[] render(final TriangleMesh mesh, final String name, final boolean twoSided) throws IOException {
        final Path obj = dir.resolve(name + ".obj");
        try (Writer w = Files.newBufferedWriter(obj)) {
            ObjWriter.write(mesh, "raytracer test: " + name, w);
        }
        final Path scene = dir.resolve(name + ".yaml");
        Files.writeString(scene, String.join("\n",
                "image: { width: 48, height: 36, supersample: 1 }",
                "camera: { position: [0, 1, -5], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 40 }",
                "lights: [ { position: [-4, 5, -6] } ]",
                "objects:",
                "  - { mesh: { file: " + obj.getFileName() + ", two-sided: " + twoSided + " },"
                        + " material: { phong: { inner: { color: [1, 0.8, 0.2] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.9 } } }",
                ""));
        final Path png = dir.resolve(name + (twoSided ? "" : "-one-sided") + ".png");
        final ByteArrayOutputStream err = new ByteArrayOutputStream();
        final int code = Cli.run(new String[] { scene.toString(), "-o", png.toString(), "--quiet" },
                new PrintStream(new ByteArrayOutputStream()), new PrintStream(err, true, StandardCharsets.UTF_8));
        assertEquals(RenderCommand.OK, code, err.toString(StandardCharsets.UTF_8));
        return Png.read(png, new int[2]);
    }

    private static long brightness(final int[] pixels) {
        long sum = 0;
        for (final int p : pixels)
            sum += (p >> 16 & 255) + (p >> 8 & 255) + (p & 255);
        return sum;
    }

    @Test
    void render_anyWinding_samePicture() throws IOException {
        final TriangleMesh ball = SubdividedOctahedron.generate(3, d -> 1.5);

        final int[] asGenerated = render(wound(ball, 0), "generated", true);

        assertArrayEquals(asGenerated, render(wound(ball, 1), "reversed", true), "every face reversed");
        assertArrayEquals(asGenerated, render(wound(ball, 2), "mixed", true), "every other face reversed");
    }

    @Test
    void render_oneSided_facesWoundTheOtherWayAreDark() throws IOException {
        final TriangleMesh ball = SubdividedOctahedron.generate(3, d -> 1.5);

        final long generated = brightness(render(wound(ball, 0), "generated", false));
        final long reversed = brightness(render(wound(ball, 1), "reversed", false));
        final long lit = brightness(render(wound(ball, 0), "generated", true));

        // One winding is the course's front and renders as the two-sided mesh; the other shows ambient only.
        assertEquals(lit, Math.max(generated, reversed));
        assertTrue(Math.min(generated, reversed) * 3 < Math.max(generated, reversed),
                "one-sided: " + generated + " and " + reversed);
    }
}
