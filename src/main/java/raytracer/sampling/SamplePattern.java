package raytracer.sampling;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * Where a pixel's superSample² samples go. All three cover the course's pixel, the square from half
 * a pixel up and left of the pixel's corner ({@link SampleGrid}); only the course's grid puts every
 * sample on the left and upper edge of its cell, so that its mean is shifted by half a cell.
 */
public enum SamplePattern {
    /** The course's regular grid ({@link SampleGrid}): the course's picture, exactly. */
    COURSE,
    /**
     * Stratified jitter: one uniformly random sample in each of the s × s cells. Turns the grid's
     * aliasing into noise, and its expected error on an edge falls as s⁻³ᐟ² instead of s⁻¹.
     */
    JITTER,
    /**
     * Owen-scrambled Sobol points: stratified like jitter at every power of two at once, so that
     * any prefix of the samples (what adaptive sampling takes) is spread over the pixel too.
     */
    SOBOL;

    /** The name the command line and scene files use. */
    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The pattern of that name, in any case, or an IllegalArgumentException that lists the names. */
    public static SamplePattern byId(final String id) {
        for (final SamplePattern p : values())
            if (p.id().equalsIgnoreCase(id))
                return p;
        throw new IllegalArgumentException("unknown sampler '" + id + "' (" + names() + ")");
    }

    /** The patterns whose samples a seed places: every one but the course's grid. */
    public static List<SamplePattern> seeded() {
        return Arrays.stream(values()).filter(p -> p != COURSE).toList();
    }

    /** The names, for messages: "course, jitter or sobol". */
    public static String names() {
        final SamplePattern[] all = values();
        final StringBuilder b = new StringBuilder();
        for (int i = 0; i < all.length; i++)
            b.append(i == 0 ? "" : i == all.length - 1 ? " or " : ", ").append(all[i].id());
        return b.toString();
    }
}
