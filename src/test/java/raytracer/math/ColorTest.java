package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class ColorTest {

    @Test
    void constructor_outOfRange_clampsEachChannel() {
        final Color c = new Color(-1, 0.5f, 7);

        assertEquals(0, c.x());
        assertEquals(0.5f, c.y());
        assertEquals(1, c.z());
    }

    @Test
    void add_overflowingSum_staysClamped() {
        assertEquals(Color.WHITE, Color.GRAY.add(Color.WHITE));
    }

    @Test
    void rgb_packsTruncatedChannels() {
        assertEquals(0xFF7F00, new Color(1, 0.5f, 0).rgb());
        assertEquals(0xFFFFFF, Color.WHITE.rgb());
        assertEquals(0x000000, Color.BLACK.rgb());
    }

    @Test
    void constants_haveTheirChannels() {
        assertEquals(new Color(1, 1, 0), Color.YELLOW);
        assertEquals(new Color(1, 0, 1), Color.MAGENTA);
        assertEquals(new Color(0, 1, 1), Color.CYAN);
        assertEquals(new Color(0.5f, 0.5f, 0.5f), Color.GRAY);
    }
}
