package raytracer.pixels;

/**
 * When a pixel stops taking samples: after all superSample² of them, by the corner rule, or when
 * the estimated error of its mean is small enough.
 */
public sealed interface StopRule permits StopRule.AllSamples, StopRule.Corners, StopRule.ErrorBelow {

    /** Every sample of every pixel, as the course takes them. */
    StopRule ALL = new AllSamples();

    /** Whether the samples must come in an order that spreads every prefix over the pixel. */
    default boolean progressive() {
        return false;
    }

    /** Every sample. */
    record AllSamples() implements StopRule {
    }

    /**
     * First only the four corner samples of each pixel's grid, the others only where those differ by
     * more than threshold in some channel (on the 0–1 scale). Flat regions then cost 4 samples
     * instead of s²; only grids of 3 × 3 and more can save any. Only for the course's grid.
     */
    record Corners(float threshold) implements StopRule {

        /** The threshold the command line and the benchmark use: 2 of 255 levels. */
        public static final float DEFAULT_THRESHOLD = 2 / 255f;

        public Corners {
            if (!(threshold >= 0))
                throw new IllegalArgumentException(
                        "the adaptive threshold " + threshold + " is not a non-negative number");
        }
    }

    /**
     * Samples in batches of {@link #BATCH}, after at least minSamples, until the estimated standard
     * error of the pixel's mean is below levels (on the 0–255 scale, in every channel) or all s² are
     * taken; 0 takes them all. The estimate is the samples' standard deviation over √n; minSamples
     * guards against features so thin that the first few samples all miss them.
     */
    record ErrorBelow(float levels, int minSamples) implements StopRule {

        /** The fewest samples a pixel takes when the command line does not say. */
        public static final int DEFAULT_MIN_SAMPLES = 8;
        /** Samples taken between two looks at the error. */
        public static final int BATCH = 4;

        /** Below levels, after at least minSamples, or {@link #DEFAULT_MIN_SAMPLES} where that is null. */
        public static ErrorBelow of(final float levels, final Integer minSamples) {
            return new ErrorBelow(levels, minSamples != null ? minSamples : DEFAULT_MIN_SAMPLES);
        }

        public ErrorBelow {
            if (!(levels >= 0 && levels <= 255))
                throw new IllegalArgumentException("the error threshold " + levels + " is not between 0 and 255 levels");
            if (minSamples < 2)
                throw new IllegalArgumentException("the minimum sample count " + minSamples
                        + " is below 2 (an error needs two samples to be estimated)");
        }

        @Override
        public boolean progressive() {
            return true;
        }
    }
}
