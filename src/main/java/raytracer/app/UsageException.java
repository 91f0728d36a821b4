package raytracer.app;

/** A command line or input the user must fix; reported as one line, with exit code 2. */
public final class UsageException extends Exception {

    private static final long serialVersionUID = 1L;

    public UsageException(final String message) {
        super(message);
    }
}
