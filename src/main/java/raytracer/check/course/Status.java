package raytracer.check.course;

/** How a check ended. */
public enum Status {
    PASS, FAIL,
    /** The check threw, or its JVM died under it (System.exit, a crash). */
    ERROR,
    /** The check did not finish within its time. */
    TIMEOUT,
    /** The check could not be run here (missing data); neither a pass nor a failure. */
    SKIP
}
