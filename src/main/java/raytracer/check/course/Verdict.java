package raytracer.check.course;

/**
 * What a check found: its status, a short figure a person reads ("0 of 5,000 rays missed") and,
 * for the speed checks, the seconds measured (NaN otherwise).
 */
public record Verdict(Status status, String figure, double seconds) {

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
        return new Verdict(Status.PASS, figure, seconds);
    }
}
