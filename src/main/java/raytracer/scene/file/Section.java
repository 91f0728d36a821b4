package raytracer.scene.file;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;

/**
 * Typed, checked access to a mapping of a scene file: every read names the key, every error names
 * the file, line and key, and {@link #done()} rejects the keys nobody asked for.
 */
final class Section {

    final String file;
    final String path;
    final YamlNode node;
    private final Set<String> read = new HashSet<>();
    private final Set<String> allowed;

    Section(final String file, final String path, final YamlNode node, final String... allowed) {
        if (node.kind != YamlNode.Kind.MAP)
            throw node.error(path, "should be a mapping, found " + node.describe(), null);
        this.file = file;
        this.path = path;
        this.node = node;
        this.allowed = new TreeSet<>(List.of(allowed));
        // A misspelt key is named where it stands, before anything it should have been is missed.
        if (allowed.length > 0)
            for (final String key : node.map.keySet())
                if (!this.allowed.contains(key))
                    throw unknown(key);
    }

    /** A section the file leaves out: every key has its default. */
    static Section empty(final String file, final String path) {
        return new Section(file, path, YamlNode.emptyMap(file));
    }

    /** An error at the key (where it stands, or at the section when it is missing). */
    SceneFileException error(final String key, final String problem) {
        final int[] place = node.keyPlaces.get(key);
        return place == null ? node.error(qualified(key), problem, null)
                : node.source.error(place[0], place[1], qualified(key), problem, null);
    }

    /** An error at the value at, about the key. */
    SceneFileException error(final YamlNode at, final String key, final String problem, final Throwable cause) {
        return at.error(qualified(key), problem, cause);
    }

    private SceneFileException unknown(final String key) {
        return error(key, "is not a known key" + Nearest.suggestion(key, allowed) + "; expected "
                + String.join(", ", allowed));
    }

    String qualified(final String key) {
        return key.isEmpty() ? path : path.isEmpty() ? key : path + "." + key;
    }

    boolean has(final String key) {
        return node.map.containsKey(key);
    }

    YamlNode get(final String key) {
        if (!allowed.contains(key))
            throw new IllegalStateException("reading undeclared key " + key);
        read.add(key);
        final YamlNode v = node.map.get(key);
        if (v == null)
            throw error(key, "is missing");
        return v;
    }

    Section section(final String key, final String... keys) {
        return new Section(file, qualified(key), get(key), keys);
    }

    List<YamlNode> list(final String key) {
        final YamlNode v = get(key);
        if (v.kind != YamlNode.Kind.LIST)
            throw error(v, key, "should be a list, found " + v.describe(), null);
        return v.list;
    }

    float number(final String key) {
        return number(get(key), key);
    }

    float number(final String key, final float otherwise) {
        return has(key) ? number(key) : otherwise;
    }

    /** A whole number in [lo, hi]: sizes, bounded so a typo cannot exhaust memory. */
    int bounded(final String key, final int otherwise, final int lo, final int hi) {
        final int v = integer(key, otherwise);
        if (v < lo || v > hi)
            throw error(key, "should be between " + lo + " and " + hi + ", found " + v);
        return v;
    }

    int integer(final String key, final int otherwise) {
        if (!has(key))
            return otherwise;
        final YamlNode v = get(key);
        final float f = number(v, key);
        if (f != Math.rint(f) || Math.abs(f) > 1e9f)
            throw error(v, key, "should be a whole number, found " + v.describe(), null);
        return (int) f;
    }

    String string(final String key) {
        final YamlNode v = get(key);
        if (v.kind != YamlNode.Kind.SCALAR)
            throw error(v, key, "should be text, found " + v.describe(), null);
        return v.text;
    }

    /** A yes-or-no key: true or false, as YAML writes them; anything else is an error naming the key. */
    boolean flag(final String key, final boolean otherwise) {
        if (!has(key))
            return otherwise;
        final YamlNode v = get(key);
        if (v.kind != YamlNode.Kind.SCALAR || !(v.text.equals("true") || v.text.equals("false")))
            throw error(v, key, "should be true or false, found " + v.describe(), null);
        return v.text.equals("true");
    }

    float number(final YamlNode v, final String key) {
        if (v.kind != YamlNode.Kind.SCALAR || !v.number)
            throw error(v, key, "should be a number, found " + v.describe(), null);
        final float f;
        try {
            f = Float.parseFloat(v.text);
        } catch (final NumberFormatException e) {
            // YAML's other number forms (.inf, .nan, 0x10, 1_000) are not taken.
            throw error(v, key, "should be a plain decimal number, found " + v.text, null);
        }
        if (!Float.isFinite(f))
            throw error(v, key, "should be a finite number, found " + v.text, null);
        return f;
    }

    float[] triple(final YamlNode v, final String key) {
        return triple(v, key, "[x, y, z]");
    }

    /** Three numbers, named in the message as shape says ("[x, y, z]", "[r, g, b]"). */
    private float[] triple(final YamlNode v, final String key, final String shape) {
        if (v.kind != YamlNode.Kind.LIST || v.list.size() != 3)
            throw error(v, key, "should be a list of 3 numbers " + shape + ", found " + v.describe()
                    + (v.kind == YamlNode.Kind.LIST ? " of " + v.list.size() : ""), null);
        return new float[] { number(v.list.get(0), key), number(v.list.get(1), key), number(v.list.get(2), key) };
    }

    Point point(final String key) {
        return point(get(key), key);
    }

    Point point(final YamlNode v, final String key) {
        final float[] t = triple(v, key);
        return new Point(t[0], t[1], t[2]);
    }

    Vec3 vector(final String key) {
        final float[] t = triple(get(key), key);
        return new Vec3(t[0], t[1], t[2]);
    }

    Color color(final String key) {
        final YamlNode v = get(key);
        final float[] t = triple(v, key, "[r, g, b]");
        for (final float c : t)
            if (c < 0 || c > 1)
                throw error(v, key, "colour channels go from 0 to 1, found " + c, null);
        return new Color(t[0], t[1], t[2]);
    }

    /** Marks keys as used without reading them: settings that another choice made irrelevant. */
    void skip(final String... keys) {
        for (final String key : keys)
            if (has(key))
                get(key);
    }

    /** Rejects keys that were not read; call after reading a section. */
    void done() {
        for (final String key : node.map.keySet())
            if (!read.contains(key))
                throw allowed.contains(key) ? error(key, "is not used here") : unknown(key);
    }
}
