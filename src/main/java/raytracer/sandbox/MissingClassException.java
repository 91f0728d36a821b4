package raytracer.sandbox;

/**
 * A class the course asks a submission to write that it does not have, or that did not compile: the
 * loader's answer, so that what the submission lacks is never filled in by the tool's own class. Its
 * message is the sentence a report shows ("Phong is missing from the submission").
 */
public final class MissingClassException extends ClassNotFoundException {

    private static final long serialVersionUID = 1L;

    MissingClassException(final String message) {
        super(message);
    }

    /** The missing class's sentence, if the throwable or one of its causes is one; else null. */
    public static String sentence(final Throwable thrown) {
        for (Throwable t = thrown; t != null; t = t.getCause() == t ? null : t.getCause())
            if (t instanceof MissingClassException)
                return t.getMessage();
        return null;
    }
}
