package raytracer.render;

/** A render that did not complete; its cause is the failure of the first tile that failed. */
public final class RenderException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    public RenderException(final String message, final Throwable cause) {
        super(message, cause);
    }
}
