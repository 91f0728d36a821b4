package raytracer.obj;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;

@Tag("project")
class ObjWriterTest {

    @Test
    void write_thenParse_givesTheSameMesh() throws Exception {
        final TriangleMesh mesh = SubdividedOctahedron.generate(1, d -> 1.5 + d[0]);
        final StringWriter out = new StringWriter();

        ObjWriter.write(mesh, "two\nlines", out);
        final TriangleMesh back = ObjParser.parse(new ByteArrayInputStream(out.toString().getBytes(StandardCharsets.UTF_8)),
                "test", 1, 0, 0, 0);

        assertEquals(mesh.vertexCount(), back.vertexCount());
        assertEquals(mesh.triangleCount(), back.triangleCount());
        for (int v = 0; v < mesh.vertexCount(); v++)
            for (int k = 0; k < 3; k++)
                assertEquals(mesh.coordinate(v, k), back.coordinate(v, k));
        for (int t = 0; t < mesh.triangleCount(); t++)
            for (int c = 0; c < 3; c++)
                assertEquals(mesh.corner(t, c), back.corner(t, c));
    }

    @Test
    void write_smallAndLargeCoordinates_arePlainDecimalsThatReadBackExactly() throws Exception {
        final float[] values = { -8.3171576E-4f, 2.4484098E-4f, 1.0E-7f, 123456.78f, -0f, Float.MIN_NORMAL };
        for (final float f : values) {
            final String text = ObjWriter.plain(f);

            assertTrue(text.matches("-?[0-9]+(\\.[0-9]+)?"), text);
            assertEquals(Float.floatToIntBits(f), Float.floatToIntBits(Float.parseFloat(text)), text);
        }
    }

    @Test
    void write_theBundledModel_hasNoExponent() throws Exception {
        final String text = Files.readString(Path.of("scenes", "pebble.obj"));

        assertFalse(text.matches("(?s).*[0-9][eE][-+0-9].*"), "an exponent in scenes/pebble.obj");
    }
}
