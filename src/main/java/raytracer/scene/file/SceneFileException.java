package raytracer.scene.file;

/**
 * A scene file that cannot be used, with where: the file, the line and column, and the key; where
 * the line's text is known, the message shows it with a caret under the column, on lines of their
 * own, as a compiler shows a mistake.
 */
public final class SceneFileException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final int line, column;

    /** A problem of the whole file, or of a line whose text is not at hand. */
    public SceneFileException(final String file, final int line, final String key, final String problem,
            final Throwable cause) {
        this(file, line, 0, key, problem, null, cause);
    }

    /**
     * A problem at a place in the file.
     *
     * @param column 1-based, or 0 when unknown
     * @param text   the text of that line, or null when unknown
     */
    public SceneFileException(final String file, final int line, final int column, final String key,
            final String problem, final String text, final Throwable cause) {
        super(file + ":" + line + (column > 0 ? ":" + column : "") + ": " + (key.isEmpty() ? "" : "'" + key + "': ")
                + problem + (text == null ? "" : "\n" + text + (column > 0 ? "\n" + caret(text, column) : "")), cause);
        this.line = line;
        this.column = column;
    }

    /** Blanks up to the column, tabs kept so that the caret stands under it however tabs are shown. */
    private static String caret(final String text, final int column) {
        final StringBuilder b = new StringBuilder(column);
        for (int i = 0; i < column - 1; i++)
            b.append(i < text.length() && text.charAt(i) == '\t' ? '\t' : ' ');
        return b.append('^').toString();
    }

    /** The 1-based line of the offending key or value. */
    public int line() {
        return line;
    }

    /** The 1-based column of the offending key or value; 0 when unknown. */
    public int column() {
        return column;
    }
}
