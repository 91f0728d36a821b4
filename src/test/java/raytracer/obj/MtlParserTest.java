package raytracer.obj;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class MtlParserTest {

    private static MtlParser.Result read(final String text) {
        return MtlParser.read(text.getBytes(StandardCharsets.UTF_8), "test.mtl");
    }

    @Test
    void read_materials_keepTheirColoursAndNumbers() {
        final MtlParser.Result r = read("# from an exporter\nnewmtl red paint\nKa 1 1 1\nKd 0.8 0 0\nKs 0.5\nNs 96.5\n"
                + "d 1\nillum 2\n\nnewmtl glass\r\nkd 0 0 1\r\nTr 0.75\r\n");

        final MtlParser.Material red = r.materials().get(0), glass = r.materials().get(1);
        assertEquals(List.of("red paint", "glass"), r.materials().stream().map(MtlParser.Material::name).toList());
        assertArrayEquals(new float[] { 0.8f, 0, 0 }, red.kd());
        assertArrayEquals(new float[] { 0.5f, 0.5f, 0.5f }, red.ks());
        assertEquals(96.5f, red.ns());
        assertEquals(2, red.illum());
        assertEquals(0.25f, glass.dissolve());
        assertEquals(10, glass.line());
    }

    @Test
    void read_absentValues_areNullNaNOrOpaque() {
        final MtlParser.Material m = read("newmtl plain\n").materials().get(0);

        assertNull(m.kd());
        assertNull(m.texture());
        assertTrue(Float.isNaN(m.ns()));
        assertEquals(1, m.dissolve());
        assertEquals(-1, m.illum());
    }

    @Test
    void read_textureAfterOptions_isTheRestOfTheLine() {
        final MtlParser.Result r = read("newmtl t\nmap_Kd -s 2 2 1 -clamp on textures/my wood.png\n");

        assertEquals(new MaterialUse.Named("textures/my wood.png", 2), r.materials().get(0).texture());
        assertEquals("1 map_Kd -clamp, 1 map_Kd -s", r.describeIgnored());
    }

    @Test
    void read_otherStatements_areCountedByKeyword() {
        final MtlParser.Result r = read("Kd 1 1 1\nnewmtl m\nNi 1.45\nmap_Bump n.png\nKd spectral ident.rfl\nmap_Bump b.png\n");

        assertEquals("1 Kd before any newmtl, 1 Kd spectral, 1 Ni, 2 map_Bump", r.describeIgnored());
    }

    @Test
    void read_brokenNumber_isAnErrorNamingTheLine() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class, () -> read("newmtl m\nKd 1 0,5 0\n"));

        assertEquals("test.mtl:2: \"0,5\" is not a number in \"Kd 1 0,5 0\"", e.getMessage());
    }

    @Test
    void read_valueOutOfRange_isAnError() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class, () -> read("newmtl m\nd 1.5\n"));

        assertTrue(e.getMessage().startsWith("test.mtl:2: d should be from 0 to 1, found 1.5"), e.getMessage());
    }

    @Test
    void read_twoNumbersForAColour_isAnError() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class, () -> read("newmtl m\nKs 1 1\n"));

        assertTrue(e.getMessage().contains("Ks needs 1 or 3 numbers, found 2"), e.getMessage());
    }

    @Test
    void read_binaryFile_isAnError() {
        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class, () -> read("newmtl m\n\u0001\u0002\n"));

        assertTrue(e.getMessage().contains("is not text: is this an MTL file?"), e.getMessage());
    }
}
