package raytracer.check.course;

/** One check: the report's section and a name unique among all checks (no spaces), and what it does. */
public record Check(String section, String name, Body body) {

    /** The check's work, in the JVM that holds the implementation. */
    @FunctionalInterface
    public interface Body {
        Verdict run(Setup setup) throws Exception;
    }
}
