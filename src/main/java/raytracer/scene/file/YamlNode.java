package raytracer.scene.file;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import com.fasterxml.jackson.dataformat.yaml.YAMLParser;

import org.yaml.snakeyaml.error.Mark;
import org.yaml.snakeyaml.error.MarkedYAMLException;

/**
 * A YAML document as a tree that remembers the line and column of every key and value, and the
 * document's text, so that errors can name the place and show it. Parsed by
 * jackson-dataformat-yaml's streaming parser.
 */
final class YamlNode {

    enum Kind {
        MAP, LIST, SCALAR, NULL
    }

    /** A document's name and lines, for messages that show where a mistake is. */
    record Source(String file, List<String> lines) {

        static Source of(final String file, final String text) {
            final String body = text.startsWith("\uFEFF") ? text.substring(1) : text;
            return new Source(file, List.of(body.split("\r\n|\r|\n", -1)));
        }

        /** The text of the 1-based line n, or null beyond the document. */
        String line(final int n) {
            return n >= 1 && n <= lines.size() ? lines.get(n - 1) : null;
        }

        /** An error at line and column (1-based; 0 for none) showing that line. */
        SceneFileException error(final int line, final int column, final String key, final String problem,
                final Throwable cause) {
            return new SceneFileException(file, line, column, key, problem, line(line), cause);
        }
    }

    final Kind kind;
    final Source source;
    final int line, column;
    final String text;
    final boolean number;
    final Map<String, YamlNode> map;
    /** Where each key of a mapping stands: its line and column. */
    final Map<String, int[]> keyPlaces;
    final List<YamlNode> list;

    private YamlNode(final Kind kind, final Source source, final int line, final int column, final String text,
            final boolean number, final Map<String, YamlNode> map, final Map<String, int[]> keyPlaces,
            final List<YamlNode> list) {
        this.kind = kind;
        this.source = source;
        this.line = line;
        this.column = column;
        this.text = text;
        this.number = number;
        this.map = map;
        this.keyPlaces = keyPlaces;
        this.list = list;
    }

    /** An empty mapping, for a section a file leaves out. */
    static YamlNode emptyMap(final String file) {
        return new YamlNode(Kind.MAP, new Source(file, List.of()), 1, 0, null, false, Map.of(), Map.of(), null);
    }

    /** An error at this node, showing its line. */
    SceneFileException error(final String key, final String problem, final Throwable cause) {
        return source.error(line, column, key, problem, cause);
    }

    /** Reads one document; YAML syntax errors become SceneFileExceptions naming file, line and column. */
    static YamlNode read(final InputStream in, final String file) {
        final byte[] bytes;
        try {
            bytes = in.readAllBytes();
        } catch (final IOException e) {
            throw new SceneFileException(file, 1, "", "cannot be read: " + e.getMessage(), e);
        }
        final Source source = Source.of(file, new String(bytes, StandardCharsets.UTF_8));
        try (JsonParser p = new YAMLFactory().createParser(bytes)) {
            final JsonToken first = p.nextToken();
            if (first == null)
                throw new SceneFileException(file, 1, "", "the file is empty", null);
            final YamlNode root = read(p, source);
            if (p.nextToken() != null)
                throw at(p, source, "", "holds more than one YAML document; a scene is one");
            return root;
        } catch (final JsonProcessingException e) {
            throw syntaxError(e, source);
        } catch (final IOException e) {
            throw new SceneFileException(file, 1, "", "cannot be read: " + e.getMessage(), e);
        }
    }

    /**
     * The YAML parser's complaint at the place of the problem itself (the parser's own location is
     * where the construct it was reading began), its context ("while parsing a flow mapping") with
     * where that began, and without the parser's copy of the line, which the message shows anyway.
     */
    private static SceneFileException syntaxError(final JsonProcessingException e, final Source source) {
        for (Throwable c = e; c != null; c = c.getCause())
            if (c instanceof MarkedYAMLException m && m.getProblemMark() != null) {
                final Mark at = m.getProblemMark();
                final Mark from = m.getContextMark();
                final String context = m.getContext() == null ? ""
                        : " (" + m.getContext().strip() + (from == null || from.getLine() == at.getLine()
                                && from.getColumn() == at.getColumn() ? ""
                                        : " that begins at line " + (from.getLine() + 1) + ", column "
                                                + (from.getColumn() + 1)) + ")";
                return source.error(at.getLine() + 1, at.getColumn() + 1, "", "not valid YAML: "
                        + oneLine(m.getProblem()) + context, e);
            }
        final int line = e.getLocation() == null ? 1 : Math.max(1, e.getLocation().getLineNr());
        final int column = e.getLocation() == null ? 0 : Math.max(0, e.getLocation().getColumnNr());
        return source.error(line, column, "", "not valid YAML: " + oneLine(e.getOriginalMessage()), e);
    }

    /** The parser's words on one line; it writes a tab as \t(TAB), which is a tab to the reader. */
    private static String oneLine(final String message) {
        return message == null ? "" : message.replace("\\t(TAB)", "tab").replaceAll("\\s+", " ").strip();
    }

    /** An error at the parser's current token. */
    private static SceneFileException at(final JsonParser p, final Source source, final String key,
            final String problem) {
        final JsonLocation l = p.currentTokenLocation();
        return source.error(l.getLineNr(), Math.max(0, l.getColumnNr()), key, problem, null);
    }

    private static YamlNode read(final JsonParser p, final Source source) throws IOException {
        final JsonLocation at = p.currentTokenLocation();
        final int line = at.getLineNr(), column = Math.max(0, at.getColumnNr());
        switch (p.currentToken()) {
            case START_OBJECT: {
                final Map<String, YamlNode> map = new LinkedHashMap<>();
                final Map<String, int[]> places = new LinkedHashMap<>();
                while (p.nextToken() == JsonToken.FIELD_NAME) {
                    final String key = p.currentName();
                    final JsonLocation k = p.currentTokenLocation();
                    if (map.containsKey(key))
                        throw at(p, source, key, "appears twice");
                    p.nextToken();
                    map.put(key, read(p, source));
                    places.put(key, new int[] { k.getLineNr(), Math.max(0, k.getColumnNr()) });
                }
                return new YamlNode(Kind.MAP, source, line, column, null, false, Collections.unmodifiableMap(map),
                        Collections.unmodifiableMap(places), null);
            }
            case START_ARRAY: {
                final List<YamlNode> list = new ArrayList<>();
                while (p.nextToken() != JsonToken.END_ARRAY)
                    list.add(read(p, source));
                return new YamlNode(Kind.LIST, source, line, column, null, false, null, null,
                        Collections.unmodifiableList(list));
            }
            case VALUE_NULL:
                return new YamlNode(Kind.NULL, source, line, column, null, false, null, null, null);
            default:
                // The streaming parser hands an alias (*name) over as its name; it is refused, never read as that text.
                if (p instanceof YAMLParser && ((YAMLParser) p).isCurrentAlias())
                    throw source.error(line, column, "", "the alias *" + p.getText()
                            + " is not supported here; write the value out", null);
                return new YamlNode(Kind.SCALAR, source, line, column, p.getText(), p.currentToken().isNumeric(), null,
                        null, null);
        }
    }

    String describe() {
        switch (kind) {
            case MAP:
                return "a mapping";
            case LIST:
                return "a list";
            case NULL:
                return "nothing";
            default:
                return number ? "the number " + text : "\"" + text + "\"";
        }
    }
}
