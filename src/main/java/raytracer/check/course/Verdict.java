package raytracer.check.course;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * What a check found: its status, a short figure a person reads ("0 of 5,000 rays missed"), for the
 * speed checks the seconds measured (NaN otherwise), and the figure's numbers by name for scripts
 * ({@code failed}, {@code rays}, ...; see docs/check-json.md).
 */
public record Verdict(Status status, String figure, double seconds, Map<String, Double> numbers) {

    public Verdict {
        numbers = Collections.unmodifiableMap(new LinkedHashMap<>(numbers));
    }

    public Verdict(final Status status, final String figure, final double seconds) {
        this(status, figure, seconds, Map.of());
    }

    public static Verdict pass(final String figure) {
        return new Verdict(Status.PASS, figure, Double.NaN);
    }

    public static Verdict fail(final String figure) {
        return new Verdict(Status.FAIL, figure, Double.NaN);
    }

    public static Verdict skip(final String figure) {
        return new Verdict(Status.SKIP, figure, Double.NaN);
    }

    public static Verdict of(final boolean passed, final String figure) {
        return passed ? pass(figure) : fail(figure);
    }

    /** A verdict on counted cases; with none counted nothing was tested, which is a skip, not a pass. */
    public static Verdict counted(final long cases, final boolean passed, final String figure) {
        return cases == 0 ? skip("nothing to test: " + figure) : of(passed, figure);
    }

    /** A measured time, passed; the parent compares it with the project's. */
    public static Verdict timed(final double seconds, final String figure) {
        return new Verdict(Status.PASS, figure, seconds).with("seconds", seconds);
    }

    /** This verdict with one more named number (replacing one of the same name). */
    public Verdict with(final String name, final double value) {
        final Map<String, Double> more = new LinkedHashMap<>(numbers);
        more.put(name, value);
        return new Verdict(status, figure, seconds, more);
    }

    /** This verdict with another figure, its numbers kept. */
    public Verdict withFigure(final String figure) {
        return new Verdict(status, figure, seconds, numbers);
    }
}
