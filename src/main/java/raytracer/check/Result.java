package raytracer.check;

import raytracer.check.course.Basis;
import raytracer.check.course.Status;

/**
 * One line of the report, with what its check rests on and how long it took in seconds (NaN where it
 * did not run to a verdict).
 */
public record Result(String section, String name, Basis basis, Status status, String figure, double seconds) {

    /** Whether the result counts towards the course verdict (or only under --strict). */
    public boolean course() {
        return basis.course();
    }
}
