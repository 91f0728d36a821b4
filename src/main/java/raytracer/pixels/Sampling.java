package raytracer.pixels;

import raytracer.sampling.SamplePattern;

/**
 * How a render samples its pixels: where the samples go (pattern; seed moves the jitter and Sobol
 * positions, the course's grid has none) and when a pixel stops taking them.
 */
public record Sampling(SamplePattern pattern, long seed, StopRule stop) {

    /** The seed of the jitter and Sobol samplers when none is given. */
    public static final long DEFAULT_SEED = 1;

    /** The course's: every sample of its grid. */
    public static final Sampling COURSE = new Sampling(SamplePattern.COURSE, DEFAULT_SEED, StopRule.ALL);

    public Sampling {
        if (pattern == null)
            throw new IllegalArgumentException("the sample pattern is null");
        if (stop == null)
            throw new IllegalArgumentException("the stop rule is null");
        if (stop instanceof StopRule.Corners && pattern != SamplePattern.COURSE)
            throw new IllegalArgumentException("the corner rule (adaptive) needs the course's grid, not the "
                    + pattern.id() + " sampler; errorAdaptive works with every sampler");
    }

    public Sampling pattern(final SamplePattern changed, final long changedSeed) {
        return new Sampling(changed, changedSeed, stop);
    }

    public Sampling stop(final StopRule changed) {
        return new Sampling(pattern, seed, changed);
    }
}
