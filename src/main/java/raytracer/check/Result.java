package raytracer.check;

import java.util.Map;

import raytracer.check.course.Basis;
import raytracer.check.course.Status;

/**
 * One line of the report, with what its check rests on, how long it took in seconds (NaN where it
 * did not run to a verdict) and the figure's numbers by name.
 */
public record Result(String section, String name, Basis basis, Status status, String figure, double seconds,
        Map<String, Double> numbers) {

    public Result(final String section, final String name, final Basis basis, final Status status, final String figure,
            final double seconds) {
        this(section, name, basis, status, figure, seconds, Map.of());
    }

    /** Whether the result counts towards the course verdict (or only under --strict). */
    public boolean course() {
        return basis.course();
    }
}
