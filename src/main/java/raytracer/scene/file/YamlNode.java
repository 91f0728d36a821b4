package raytracer.scene.file;

import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import com.fasterxml.jackson.dataformat.yaml.YAMLParser;

/**
 * A YAML document as a tree that remembers the line of every value, so that errors can name it.
 * Parsed by jackson-dataformat-yaml's streaming parser.
 */
final class YamlNode {

    enum Kind {
        MAP, LIST, SCALAR, NULL
    }

    final Kind kind;
    final int line;
    final String text;
    final boolean number;
    final Map<String, YamlNode> map;
    final Map<String, Integer> keyLines;
    final List<YamlNode> list;

    private YamlNode(final Kind kind, final int line, final String text, final boolean number,
            final Map<String, YamlNode> map, final Map<String, Integer> keyLines, final List<YamlNode> list) {
        this.kind = kind;
        this.line = line;
        this.text = text;
        this.number = number;
        this.map = map;
        this.keyLines = keyLines;
        this.list = list;
    }

    /** An empty mapping, for a section a file leaves out. */
    static YamlNode emptyMap(final int line) {
        return new YamlNode(Kind.MAP, line, null, false, Map.of(), Map.of(), null);
    }

    /** Reads one document; YAML syntax errors become SceneFileExceptions naming file and line. */
    static YamlNode read(final InputStream in, final String file) {
        try (JsonParser p = new YAMLFactory().createParser(in)) {
            final JsonToken first = p.nextToken();
            if (first == null)
                throw new SceneFileException(file, 1, "", "the file is empty", null);
            final YamlNode root = read(p, file);
            if (p.nextToken() != null)
                throw new SceneFileException(file, p.currentTokenLocation().getLineNr(), "",
                        "holds more than one YAML document; a scene is one", null);
            return root;
        } catch (final JsonProcessingException e) {
            final int line = e.getLocation() == null ? 1 : Math.max(1, e.getLocation().getLineNr());
            throw new SceneFileException(file, line, "", "not valid YAML: "
                    + e.getOriginalMessage().replaceAll("\\s+", " ").strip(), e);
        } catch (final IOException e) {
            throw new SceneFileException(file, 1, "", "cannot be read: " + e.getMessage(), e);
        }
    }

    private static YamlNode read(final JsonParser p, final String file) throws IOException {
        final int line = p.currentTokenLocation().getLineNr();
        switch (p.currentToken()) {
            case START_OBJECT: {
                final Map<String, YamlNode> map = new LinkedHashMap<>();
                final Map<String, Integer> lines = new LinkedHashMap<>();
                while (p.nextToken() == JsonToken.FIELD_NAME) {
                    final String key = p.currentName();
                    final int keyLine = p.currentTokenLocation().getLineNr();
                    p.nextToken();
                    if (map.put(key, read(p, file)) != null)
                        throw new SceneFileException(file, keyLine, key, "appears twice", null);
                    lines.put(key, keyLine);
                }
                return new YamlNode(Kind.MAP, line, null, false, Collections.unmodifiableMap(map),
                        Collections.unmodifiableMap(lines), null);
            }
            case START_ARRAY: {
                final List<YamlNode> list = new ArrayList<>();
                while (p.nextToken() != JsonToken.END_ARRAY)
                    list.add(read(p, file));
                return new YamlNode(Kind.LIST, line, null, false, null, null, Collections.unmodifiableList(list));
            }
            case VALUE_NULL:
                return new YamlNode(Kind.NULL, line, null, false, null, null, null);
            default:
                // The streaming parser hands an alias (*name) over as its name; it is refused, never read as that text.
                if (p instanceof YAMLParser && ((YAMLParser) p).isCurrentAlias())
                    throw new SceneFileException(file, line, "", "the alias *" + p.getText()
                            + " is not supported here; write the value out", null);
                return new YamlNode(Kind.SCALAR, line, p.getText(), p.currentToken().isNumeric(), null, null, null);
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
