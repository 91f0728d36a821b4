package raytracer.check.course;

/**
 * One check: the report's section, a name unique among all checks (no spaces), what it rests on
 * (a citation of the course, or beyond it) and what it does.
 */
public record Check(String section, String name, Basis basis, Body body) {

    /** The check's work, in the JVM that holds the implementation. */
    @FunctionalInterface
    public interface Body {
        Verdict run(Setup setup) throws Exception;
    }
}
