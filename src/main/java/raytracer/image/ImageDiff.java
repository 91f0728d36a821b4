package raytracer.image;

/** How far two images of the same size are apart, on the 0–255 scale of their channels. */
public final class ImageDiff {

    private final double rmse;
    private final int maxError;
    private final int pixels;
    /** pixelsOverLevel[k]: how many pixels have a channel off by more than k levels. */
    private final int[] pixelsOverLevel = new int[257];

    private ImageDiff(final double rmse, final int maxError, final int pixels) {
        this.rmse = rmse;
        this.maxError = maxError;
        this.pixels = pixels;
    }

    /** Compares two 0xRRGGBB images of equal length. */
    public static ImageDiff of(final int[] a, final int[] b) {
        if (a.length != b.length)
            throw new IllegalArgumentException("images of " + a.length + " and " + b.length + " pixels differ in size");
        double sum = 0;
        int max = 0;
        final int[] worst = new int[a.length];
        for (int i = 0; i < a.length; i++) {
            int pixelMax = 0;
            for (int shift = 0; shift <= 16; shift += 8) {
                final int d = Math.abs((a[i] >> shift & 0xFF) - (b[i] >> shift & 0xFF));
                sum += (double) d * d;
                pixelMax = Math.max(pixelMax, d);
            }
            worst[i] = pixelMax;
            max = Math.max(max, pixelMax);
        }
        final ImageDiff diff = new ImageDiff(Math.sqrt(sum / (3.0 * a.length)), max, a.length);
        final int[] histogram = new int[256];
        for (final int w : worst)
            histogram[w]++;
        for (int level = 254; level >= 0; level--)
            diff.pixelsOverLevel[level] = diff.pixelsOverLevel[level + 1] + histogram[level + 1];
        return diff;
    }

    /** Root mean square error over all channels of all pixels. */
    public double rmse() {
        return rmse;
    }

    /** PSNR in dB against the peak 255; infinite for identical images. */
    public double psnr() {
        return 20 * Math.log10(255 / rmse);
    }

    /** The largest difference of any channel. */
    public int maxError() {
        return maxError;
    }

    /** The fraction of pixels with some channel off by more than the given number of levels. */
    public double fractionOver(final int levels) {
        return levels >= 255 ? 0 : (double) pixelsOverLevel[levels] / pixels;
    }
}
