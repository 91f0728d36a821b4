package raytracer.obj;

/** An OBJ or MTL input that cannot be read, with where (input name and line) and what was found there. */
public final class ObjSyntaxException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final String source;
    private final int line;

    public ObjSyntaxException(final String source, final int line, final String problem, final String text) {
        super(source + ":" + line + ": " + problem + (text.isBlank() ? "" : " in \"" + text + "\""));
        this.source = source;
        this.line = line;
    }

    /** A problem of the whole input, not of one line ({@link #line()} is 0). */
    public ObjSyntaxException(final String source, final String problem) {
        super(source + ": " + problem);
        this.source = source;
        this.line = 0;
    }

    /** The file name, or "stream". */
    public String source() {
        return source;
    }

    /** The 1-based line number; 0 for a problem of the whole input. */
    public int line() {
        return line;
    }
}
