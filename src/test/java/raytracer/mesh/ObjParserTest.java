package raytracer.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;

import org.junit.jupiter.api.Test;

class ObjParserTest {

    private static ObjParser.Result read(final String text) {
        return read(text.getBytes(StandardCharsets.UTF_8));
    }

    private static ObjParser.Result read(final byte[] bytes) {
        return ObjParser.read(new ByteArrayInputStream(bytes), "test.obj", 1, 0, 0, 0);
    }

    @Test
    void read_tabsRepeatedSpacesAndCrlf_areBlanks() {
        final TriangleMesh m = read("v\t0  0\t 0\r\nv 1 0 0\r\nv   0 1 0 \r\nf\t1   2\t3\r\n").mesh();

        assertEquals(3, m.vertexCount());
        assertEquals(1, m.triangleCount());
        assertEquals(1, m.coordinate(1, 0));
    }

    @Test
    void read_backslashAtLineEnd_continuesTheStatement() {
        final TriangleMesh m = read("v 0 0 0\nv 1 0 \\\n 0\nv 0 1 0\nf 1 \\\r\n2 3\n").mesh();

        assertEquals(3, m.vertexCount());
        assertEquals(1, m.triangleCount());
        assertEquals(2, m.corner(0, 2));
    }

    @Test
    void read_backslashInComment_doesNotContinue() {
        final TriangleMesh m = read("# a comment \\\nv 0 0 0\n").mesh();

        assertEquals(1, m.vertexCount());
    }

    @Test
    void read_facesWithoutArea_areSkippedAndCounted() {
        final ObjParser.Result r = read("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 4\nf 1 2 4\n");

        assertEquals(1, r.mesh().triangleCount());
        assertEquals(2, r.degenerateFaces());
    }

    @Test
    void read_utf8Names_areIgnoredLikeOtherStatements() {
        assertEquals(1, read("o Würfel\ng Kopf\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Grün\nf 1 2 3\n").mesh().triangleCount());
    }

    @Test
    void read_binaryData_isRejectedNamingTheByte() {
        final byte[] png = { (byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13 };

        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class, () -> read(png));

        assertTrue(e.getMessage().startsWith("test.obj:2: byte 0x1a is not text"), e.getMessage());
    }

    @Test
    void read_numbers_matchFloatParseFloatExactly() {
        final String[] numbers = { "-3.4101800e-003", "1.3031957e-001", "0.1", "1e-7", "123456789.123", "-0", "7",
                ".5", "5.", "3.4028234e38", "1.17549435E-38", "0.30000000000000004", "9007199254740993" };
        final StringBuilder obj = new StringBuilder();
        for (final String n : numbers)
            obj.append("v ").append(n).append(" 0 0\n");

        final TriangleMesh m = read(obj.toString()).mesh();

        // The parser places v at v·scale + translate, here v·1 + 0 (which turns −0 into +0).
        for (int i = 0; i < numbers.length; i++)
            assertEquals(Float.floatToIntBits(Float.parseFloat(numbers[i]) * 1f + 0f),
                    Float.floatToIntBits(m.coordinate(i, 0)), numbers[i]);
    }
}
