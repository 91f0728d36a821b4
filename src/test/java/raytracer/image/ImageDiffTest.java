package raytracer.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class ImageDiffTest {

    @Test
    void of_identicalImages_hasNoError() {
        final ImageDiff d = ImageDiff.of(new int[] { 0x123456, 0xFFFFFF }, new int[] { 0x123456, 0xFFFFFF });

        assertEquals(0, d.rmse());
        assertEquals(0, d.maxError());
        assertEquals(Double.POSITIVE_INFINITY, d.psnr());
    }

    @Test
    void of_oneChannelOff_countsRmseMaxAndShare() {
        final ImageDiff d = ImageDiff.of(new int[] { 0x000000, 0x000000 }, new int[] { 0x0C0000, 0x000000 });

        assertEquals(Math.sqrt(144 / 6.0), d.rmse(), 1e-12);
        assertEquals(12, d.maxError());
        assertEquals(0.5, d.fractionOver(8));
        assertEquals(0.5, d.fractionOver(11));
        assertEquals(0, d.fractionOver(12));
    }

    @Test
    void of_differentSizes_throws() {
        assertThrows(IllegalArgumentException.class, () -> ImageDiff.of(new int[1], new int[2]));
    }
}
