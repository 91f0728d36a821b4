package raytracer.core;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class HitTest {

    @Test
    void yesAndNo_areSingletonsThatSayWhetherHit() {
        assertSame(Hit.Yes.get(), Hit.Yes.get());
        assertSame(Hit.No.get(), Hit.No.get());
        assertTrue(Hit.Yes.get().hits());
        assertFalse(Hit.No.get().hits());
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
