package raytracer.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class MaterialsTest {

    @Test
    void foreign_anywhereInside_makesTheMaterialForeign() {
        final Materials m = new Materials();
        final int red = m.color(1, 0, 0), user = m.foreign();
        final int checker = m.checkerBoard(red, user, 1);
        final int phong = m.phong(checker, 0, 0, 0, 1, 0, 1);

        assertFalse(m.isForeign(red));
        assertTrue(m.isForeign(checker));
        assertTrue(m.isForeign(phong));
    }

    @Test
    void phong_overKnownMaterials_isNotForeignAndKeepsItsParameters() {
        final Materials m = new Materials();
        final int inner = m.color(0, 0, 1);
        final int phong = m.phong(inner, 0.05f, 0.05f, 0.05f, 0.4f, 1, 15);

        assertFalse(m.isForeign(phong));
        assertEquals(Materials.PHONG, m.kind(phong));
        assertEquals(inner, m.first(phong));
        assertEquals(15, m.param(phong, 5));
    }

    @Test
    void checkerBoard_ofAnUndefinedMaterial_throws() {
        final Materials m = new Materials();
        final int red = m.color(1, 0, 0);

        assertThrows(IllegalArgumentException.class, () -> m.checkerBoard(red, red + 1, 1));
    }

    @Test
    void byTriangle_overAForeignMaterial_isForeign() {
        final Materials m = new Materials();
        final int red = m.color(1, 0, 0), user = m.foreign();

        assertFalse(m.isForeign(m.byTriangle(new int[] { red, red })));
        assertTrue(m.isForeign(m.byTriangle(new int[] { red, user })));
    }

    @Test
    void byTriangle_ofAnUndefinedMaterial_throws() {
        final Materials m = new Materials();

        assertThrows(IllegalArgumentException.class, () -> m.byTriangle(new int[] { 0 }));
    }

    @Test
    void texture_ofTooFewTexels_throws() {
        final Materials m = new Materials();

        assertThrows(IllegalArgumentException.class, () -> m.texture(new int[3], 2, 2, 1, 1, 1));
    }
}
