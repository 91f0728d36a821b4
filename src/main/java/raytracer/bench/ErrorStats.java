package raytracer.bench;

/** How far an 8-bit render is from its ground truth, on the 0–255 scale. */
record ErrorStats(double rmse, double psnr, double maxAbs, double shareOver2) {

    /**
     * The course truncates each channel to an 8-bit level v, which stands for [v, v + 1): the render is
     * taken at v + 0.5, so that a perfect render of a smooth image does not count the truncation.
     */
    static ErrorStats of(final int[] render, final GroundTruth truth) {
        if (render.length != truth.width() * truth.height())
            throw new IllegalArgumentException("render of " + render.length + " pixels against a ground truth of "
                    + truth.width() + "x" + truth.height());
        double sum = 0, max = 0;
        int over = 0;
        for (int i = 0; i < render.length; i++) {
            double worst = 0;
            for (int c = 0; c < 3; c++) {
                final double v = (render[i] >> (16 - 8 * c) & 0xFF) + 0.5;
                final double d = Math.abs(v - truth.level(i, c));
                sum += d * d;
                worst = Math.max(worst, d);
            }
            max = Math.max(max, worst);
            if (worst > 2)
                over++;
        }
        final double rmse = Math.sqrt(sum / (3.0 * render.length));
        return new ErrorStats(rmse, 20 * Math.log10(255 / rmse), max, (double) over / render.length);
    }
}
