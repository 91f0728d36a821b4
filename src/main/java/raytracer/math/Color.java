package raytracer.math;

/** An immutable RGB colour; every channel is clamped to [0, 1] on construction. */
public final class Color extends Vec4<Color, Color> {

    public static final Color BLACK = new Color(0, 0, 0);
    public static final Color RED = new Color(1, 0, 0);
    public static final Color GREEN = new Color(0, 1, 0);
    public static final Color BLUE = new Color(0, 0, 1);
    public static final Color YELLOW = new Color(1, 1, 0);
    public static final Color MAGENTA = new Color(1, 0, 1);
    public static final Color CYAN = new Color(0, 1, 1);
    public static final Color GRAY = new Color(0.5f, 0.5f, 0.5f);
    public static final Color WHITE = new Color(1, 1, 1);

    public Color(final float r, final float g, final float b) {
        super(clamp(r), clamp(g), clamp(b), 0);
    }

    @Override
    protected Color create(final float r, final float g, final float b, final float a) {
        return new Color(r, g, b);
    }

    /**
     * A channel as a colour holds it: clamped to [0, 1]. NaN stays NaN, as in the course, and
     * {@link #rgb()} turns it into 0 (a NaN sample darkens its pixel's channel to 0).
     */
    public static float clamp(final float c) {
        if (c > 1)
            return 1;
        return c < 0 ? 0 : c;
    }

    /** Packs the colour as 0xRRGGBB with (int)(c·255) per channel, as the course does. */
    public int rgb() {
        return rgb(x, y, z);
    }

    /** Packs channels in [0, 1] as 0xRRGGBB with (int)(c·255) each, as {@link #rgb()} does. */
    public static int rgb(final float r, final float g, final float b) {
        return (toByte(r) << 16) | (toByte(g) << 8) | toByte(b);
    }

    static int toByte(final float c) {
        return (int) (c * 255.0);
    }

    @Override
    public String toString() {
        return String.format("[%f %f %f]", x, y, z);
    }
}
