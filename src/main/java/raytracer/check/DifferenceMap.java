package raytracer.check;

/**
 * Where two pictures differ, as a picture: the first one dimmed to a quarter in grey where they agree,
 * and where they differ a colour by the largest channel difference: yellow up to 8 levels (what the
 * fidelity check tolerates), red above.
 */
final class DifferenceMap {

    private static final int TOLERATED = Checker.PIXEL_LEVELS;

    private DifferenceMap() {
    }

    static int[] of(final int[] a, final int[] b) {
        final int[] map = new int[a.length];
        for (int i = 0; i < a.length; i++) {
            int worst = 0;
            for (int shift = 0; shift < 24; shift += 8)
                worst = Math.max(worst, Math.abs((a[i] >> shift & 0xff) - (b[i] >> shift & 0xff)));
            if (worst == 0) {
                final int grey = ((a[i] >> 16 & 0xff) + (a[i] >> 8 & 0xff) + (a[i] & 0xff)) / 12;
                map[i] = grey << 16 | grey << 8 | grey;
            } else {
                map[i] = worst <= TOLERATED ? 0xffff00 : 0xff0000;
            }
        }
        return map;
    }
}
