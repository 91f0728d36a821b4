package raytracer.check;

import java.util.List;

/**
 * One error of javac's, as javac shows it to a person: the file (relative to the submission), line and
 * column, the message, the source line and a caret under the column, then the message's detail.
 */
public record CompileError(String file, long line, long column, String message, String sourceLine) {

    /** "Plane.java:12:17: error: cannot find symbol", the source line, the caret, and the detail below. */
    public String shown() {
        final List<String> lines = message.lines().toList();
        final StringBuilder b = new StringBuilder(where()).append(": error: ")
                .append(lines.isEmpty() ? "" : lines.get(0)).append('\n');
        if (sourceLine != null) {
            b.append("    ").append(sourceLine.replace('\t', ' ')).append('\n');
            if (column > 0)
                b.append("    ").append(" ".repeat((int) Math.min(column - 1, sourceLine.length()))).append("^\n");
        }
        for (final String detail : lines.subList(Math.min(1, lines.size()), lines.size()))
            b.append("  ").append(detail.strip()).append('\n');
        return b.toString();
    }

    /** "impl/raytracer/geom/Plane.java:12:17: cannot find symbol (symbol: class Phong)", for a line of a table. */
    public String oneLine() {
        final List<String> lines = message.lines().map(l -> l.strip().replaceAll("\\s+", " ")).filter(l -> !l.isEmpty())
                .toList();
        return where() + ": " + (lines.isEmpty() ? "" : lines.get(0))
                + (lines.size() > 1 ? " (" + String.join("; ", lines.subList(1, lines.size())) + ")" : "");
    }

    private String where() {
        return file + (line > 0 ? ":" + line + (column > 0 ? ":" + column : "") : "");
    }
}
