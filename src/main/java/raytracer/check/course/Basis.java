package raytracer.check.course;

/**
 * Why a check may fail an implementation. A course check cites the sentence of the course's text or
 * Javadoc that asks for what it tests, and its result counts towards the course verdict and the exit
 * code; a check beyond the course says what it measures that the course never asks for, and its
 * result is shown but counts only under {@code --strict}.
 */
public record Basis(boolean course, String text) {

    /** A check of what the course asks; citation quotes the course (edition, section or Javadoc, sentence). */
    public static Basis course(final String citation) {
        return new Basis(true, citation);
    }

    /** A check of what the course does not ask; reason says what it measures instead. */
    public static Basis beyond(final String reason) {
        return new Basis(false, reason);
    }
}
