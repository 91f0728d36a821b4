package raytracer.scene.file;

/** A scene file that cannot be used, with where: the file, the line and the key. */
public final class SceneFileException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final int line;

    public SceneFileException(final String file, final int line, final String key, final String problem,
            final Throwable cause) {
        super(file + ":" + line + ": " + (key.isEmpty() ? "" : "'" + key + "': ") + problem, cause);
        this.line = line;
    }

    /** The 1-based line of the offending key or value. */
    public int line() {
        return line;
    }
}
