package raytracer.obj;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.mesh.TriangleMesh;

@Tag("project")
class ObjParserTest {

    private static ObjParser.Result read(final String text) {
        return read(text.getBytes(StandardCharsets.UTF_8));
    }

    private static ObjParser.Result read(final byte[] bytes) {
        return ObjParser.read(new ByteArrayInputStream(bytes), "test.obj", 1, 0, 0, 0);
    }

    /** Vertices alone: parsed as OBJReader parses, where a file without faces is no error. */
    private static TriangleMesh parse(final String text) {
        return ObjParser.parse(new ByteArrayInputStream(text.getBytes(StandardCharsets.UTF_8)), "test.obj", 1, 0, 0, 0);
    }

    @Test
    void read_noFaces_isAnError() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class, () -> read("v 0 0 0\n"));

        assertEquals("test.obj: has no faces", e.getMessage());
    }

    @Test
    void read_onlyFacesWithoutArea_isAnError() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class,
                () -> read("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"));

        assertEquals("test.obj: has no faces with an area (1 without)", e.getMessage());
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
        final TriangleMesh m = parse("# a comment \\\nv 0 0 0\n");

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

        final TriangleMesh m = parse(obj.toString());

        // The parser places v at v·scale + translate, here v·1 + 0 (which turns −0 into +0).
        for (int i = 0; i < numbers.length; i++)
            assertEquals(Float.floatToIntBits(Float.parseFloat(numbers[i]) * 1f + 0f),
                    Float.floatToIntBits(m.coordinate(i, 0)), numbers[i]);
    }

    @Test
    void read_byteOrderMark_isSkipped() {
        final byte[] text = "v 5 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".getBytes(StandardCharsets.UTF_8);
        final byte[] withMark = new byte[text.length + 3];
        withMark[0] = (byte) 0xEF;
        withMark[1] = (byte) 0xBB;
        withMark[2] = (byte) 0xBF;
        System.arraycopy(text, 0, withMark, 3, text.length);

        final TriangleMesh m = read(withMark).mesh();

        assertEquals(3, m.vertexCount());
        assertEquals(5, m.coordinate(0, 0));
    }

    @Test
    void read_carriageReturnsAlone_endLines() {
        final TriangleMesh m = read("# old Mac\rv 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r").mesh();

        assertEquals(3, m.vertexCount());
        assertEquals(1, m.triangleCount());
    }

    @Test
    void read_carriageReturnAlone_countsAsALineInMessages() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class, () -> read("v 0 0 0\rv 1 0 x\r"));

        assertEquals(2, e.line());
    }

    @Test
    void read_numberFollowedByJunk_isAnErrorNotAShorterNumber() {
        for (final String junk : new String[] { "1.#QNAN", "1.#INF", "2.5abc", "2.5f", "0x1p3", "1e", "--1", "." }) {
            final ObjSyntaxException e = assertThrows(ObjSyntaxException.class,
                    () -> read("v 0 0 " + junk + "\n"), junk);

            assertTrue(e.getMessage().contains("\"" + junk + "\" is not a number"), e.getMessage());
        }
    }

    @Test
    void read_textureCoordinatesAndNormals_areCheckedLikeVertices() {
        assertEquals(1, parse("vt 0.5\nvt 0 1\nvt 0 1 0\nvn 0 0 1\nv 0 0 0\n").vertexCount());
        for (final String bad : new String[] { "vt", "vt 0 0 0 0", "vn 0 0", "vn 0 0 1 1", "vn 0 1e999 0", "vt nan" })
            assertThrows(ObjSyntaxException.class, () -> read(bad + "\n"), bad);
    }

    @Test
    void read_facesWithNormalIndices_keepTheNormals() {
        final TriangleMesh m = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0.6 0.8\nf 1//1 2//2 3/7/-1\n"
                .replace("3/7/-1", "3//-1")).mesh();

        assertTrue(m.isSmooth(0));
        assertEquals(0, m.cornerNormal(0, 0));
        assertEquals(1, m.cornerNormal(0, 1));
        assertEquals(1, m.cornerNormal(0, 2));
        assertEquals(0.6f, m.normals()[4]);
    }

    @Test
    void read_textureAndNormalIndices_keepTheNormal() {
        final TriangleMesh m = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n" + "vt 0 0\n".repeat(5)
                + "f 1/5/1 2/5/1 3/5/1\n").mesh();

        assertTrue(m.isSmooth(0));
        assertEquals(0, m.cornerNormal(0, 2));
    }

    @Test
    void read_cornerWithoutNormal_leavesTheTriangleFlat() {
        final TriangleMesh m = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3\n").mesh();

        assertFalse(m.isSmooth(0));
    }

    @Test
    void read_normalIndexOutOfRange_isAnError() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class,
                () -> read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n"));

        assertTrue(e.getMessage().contains("normal index 2 does not name one of the 1 normals"), e.getMessage());
    }

    @Test
    void read_mirroringScale_turnsTheNormals() {
        final TriangleMesh m = ObjParser.read(new ByteArrayInputStream(
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n".getBytes(StandardCharsets.UTF_8)),
                "test.obj", -2, 0, 0, 0).mesh();

        assertEquals(-1f, m.normals()[2]);
    }

    @Test
    void read_textureIndexOutOfRange_isAnError() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class,
                () -> read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/2\n"));

        assertTrue(e.getMessage().contains("texture coordinate index 2 does not name one of the 1 texture coordinates"),
                e.getMessage());
    }

    @Test
    void read_statementsLeftOut_areCountedByKeyword_butNotTheGrouping() throws Exception {
        final String obj = "mtllib a.mtl\no thing\ng part\nusemtl red\nusemtl blue\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                + "vt 0 0\nl 1 2\nf 1 2 3\n";

        final ObjParser.Result r = ObjParser.read(
                new java.io.ByteArrayInputStream(obj.getBytes(java.nio.charset.StandardCharsets.US_ASCII)), "t", 1, 0, 0, 0);

        assertEquals("1 l", r.describeIgnored());
    }

    @Test
    void read_textureCoordinates_areKeptPerCorner() {
        final TriangleMesh m = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.5\nvt 1 0 0\nvt 0.75\nf 1/1 2/2 3/3\n").mesh();

        assertArrayEquals(new float[] { 0.25f, 0.5f, 1, 0, 0.75f, 0 }, m.textureCoordinates());
        assertTrue(m.isTextured(0));
        assertEquals(2, m.cornerTexture(0, 2));
    }

    @Test
    void read_polygonWithTextureCoordinates_givesEachFanTriangleItsCorners() {
        final TriangleMesh m = read("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                + "f 1/1/ 2/2 3/3 4/4\n").mesh();

        assertEquals(List.of(0, 2, 3), List.of(m.cornerTexture(1, 0), m.cornerTexture(1, 1), m.cornerTexture(1, 2)));
    }

    @Test
    void read_cornersWithoutTextureCoordinates_areNotTextured() {
        final TriangleMesh m = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3//\n").mesh();

        assertFalse(m.isTextured(0));
    }

    @Test
    void read_usemtl_givesEachTriangleItsMaterial() {
        final MaterialUse use = read("mtllib  my materials.mtl # the library\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                + "f 1 2 3\nusemtl red\nf 2 4 3\nusemtl blue\nf 1 2 4\nusemtl red\nf 1 4 3\nusemtl\nf 1 2 3\n").materials();

        assertEquals(List.of(new MaterialUse.Named("my materials.mtl", 1)), use.libraries());
        assertEquals(List.of(new MaterialUse.Named("red", 7), new MaterialUse.Named("blue", 9)), use.names());
        assertArrayEquals(new int[] { -1, 0, 1, 0, -1 }, use.ofTriangle());
    }

    @Test
    void read_faceWithoutArea_takesNoMaterialSlot() {
        final MaterialUse use = read("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 1 2 4\n")
                .materials();

        assertArrayEquals(new int[] { 1 }, use.ofTriangle());
    }
}
