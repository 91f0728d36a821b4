package raytracer.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class HitTest {

    @Test
    void yes_hits() {
        assertTrue(Hit.Yes.get().hits());
        assertEquals("Hit.Yes", Hit.Yes.get().toString());
    }

    @Test
    void no_doesNotHit() {
        assertFalse(Hit.No.get().hits());
        assertEquals("Hit.No", Hit.No.get().toString());
    }

    @Test
    void defaultGetters_otherThanHits_throwUnsupported() {
        final Hit h = Hit.Yes.get();

        assertThrows(UnsupportedOperationException.class, h::getParameter);
        assertThrows(UnsupportedOperationException.class, h::getPoint);
        assertThrows(UnsupportedOperationException.class, h::getNormal);
        assertThrows(UnsupportedOperationException.class, h::getUV);
        assertThrows(UnsupportedOperationException.class, h::get);
    }
}
