package raytracer.check.course;

import java.util.Set;

/**
 * One check: the report's section, a name unique among all checks (no spaces), what it rests on
 * (a citation of the course, or beyond it), what it needs besides the implementation, and what it
 * does.
 */
public record Check(String section, String name, Basis basis, Set<Need> needs, Body body) {

    /** What a check needs from the runner; the runner provides it, or skips the check saying why. */
    public enum Need {
        /** The course scene's model (the bundled one, or the one given). */
        MODEL,
        /** The expected picture of the course scene, with which the runner compares the one the check renders. */
        EXPECTED_PICTURE,
        /** The generated 200,000-triangle OBJ file. */
        LARGE_OBJ,
        /** A timing: run in a JVM of its own, after the other checks, and set beside the project's own time. */
        TIMED
    }

    public Check {
        needs = Set.copyOf(needs);
    }

    /** A check that needs nothing but the implementation. */
    public Check(final String section, final String name, final Basis basis, final Body body) {
        this(section, name, basis, Set.of(), body);
    }

    public boolean needs(final Need need) {
        return needs.contains(need);
    }

    /**
     * How many times the time limit of a check this one gets: three for one that renders the course
     * scene with the submission's classes (the course's loop, object by object, takes seconds where a
     * busy machine makes it many), one for the others.
     */
    public double timeScale() {
        return needs(Need.MODEL) ? 3 : 1;
    }

    /** The check's work, in the JVM that holds the implementation. */
    @FunctionalInterface
    public interface Body {
        Verdict run(Setup setup) throws Exception;
    }
}
