package raytracer.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.ByteArrayInputStream;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;

import org.junit.jupiter.api.Test;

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
}
