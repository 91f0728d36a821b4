package raytracer.render;

/**
 * The sizes a render may have, one set for command-line options and scene files alike: beyond them
 * a render takes longer than anyone waits, or more memory than the JVM has. Each check returns
 * what is wrong, or null.
 */
public final class RenderLimits {

    /** The longest side of an image, in pixels. */
    public static final int MAX_SIDE = 1 << 15;
    /** The largest supersampling: N × N samples per pixel. */
    public static final int MAX_SUPERSAMPLE = 64;
    /** The largest seed of the jitter and Sobol samplers: what a scene file's whole numbers reach. */
    public static final int MAX_SEED = 1_000_000_000;
    /** Samples per image at most. */
    public static final long MAX_SAMPLES = 1L << 32;
    /** Bytes a pixel takes while it is rendered and written: 4 for the 8-bit image, 12 for linear floats. */
    public static final int PNG_BYTES = 4, PFM_BYTES = 12;
    /** The share of the JVM's memory an image may take; the scene and the encoder need the rest. */
    private static final double MEMORY_SHARE = 0.6;

    private RenderLimits() {
    }

    /** Whether the image, its samples and its memory stay within the limits. */
    public static String image(final long width, final long height, final long superSample, final int bytesPerPixel) {
        final long samples = width * height * superSample * superSample;
        if (samples > MAX_SAMPLES)
            return "the image " + width + "x" + height + " at supersample " + superSample + " needs " + samples
                    + " samples, more than the limit of " + MAX_SAMPLES;
        final long bytes = width * height * bytesPerPixel, available = Runtime.getRuntime().maxMemory();
        final long forImages = (long) (MEMORY_SHARE * available);
        if (bytes > forImages || width * height * (bytesPerPixel / 4) > Integer.MAX_VALUE - 8)
            return "the image " + width + "x" + height + " needs " + bytes / (1 << 20) + " MB, more than the "
                    + forImages / (1 << 20) + " MB this JVM can give an image (of " + available / (1 << 20)
                    + " MB in all; java -Xmx… gives more)";
        return null;
    }
}
