package raytracer.scene.file;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import raytracer.core.Shader;
import raytracer.image.TextureImage;
import raytracer.math.Color;
import raytracer.shade.SingleColor;

/**
 * A scene file's materials: named ones under {@code materials}, resolved when first used (so they
 * may refer to each other in any order, but not in a circle), and ones written in place.
 */
final class SceneMaterials {

    private final String file;
    private final Path dir;
    private final Map<Path, TextureImage> images = new HashMap<>();
    private final Map<String, YamlNode> nodes = new HashMap<>();
    private final Map<String, Shader> made = new HashMap<>();
    private final Set<String> resolving = new HashSet<>();

    /** The materials of the scene file named file, whose relative paths start at dir. */
    SceneMaterials(final String file, final Path dir) {
        this.file = file;
        this.dir = dir;
    }

    /** The image the key names (relative to the scene file), each file read once. */
    TextureImage image(final Section s, final String key) {
        final String name = s.string(key);
        final Path path = dir.resolve(name).normalize();
        final TextureImage known = images.get(path);
        if (known != null)
            return known;
        final String shown = Path.of(file).resolveSibling(name).normalize().toString();
        try {
            if (Files.isDirectory(path))
                throw s.error(key, "the image file " + shown + " is a directory, not a file");
            final TextureImage image = TextureImage.read(path, path.getFileName().toString());
            images.put(path, image);
            return image;
        } catch (final NoSuchFileException e) {
            throw s.error(key, "the image file " + shown + " does not exist");
        } catch (final IOException | RuntimeException e) {
            if (e instanceof SceneFileException)
                throw (SceneFileException) e;
            throw s.error(key, "the image file " + shown + " " + (e instanceof IOException && e.getMessage() != null
                    && e.getMessage().startsWith("is ") ? e.getMessage() : "cannot be read: " + e));
        }
    }

    /** The named materials of the file, not yet resolved. */
    void declare(final Map<String, YamlNode> named) {
        nodes.putAll(named);
    }

    /** A material: the name of one under materials, or a definition in place. */
    Shader material(final Section s, final String key) {
        final YamlNode node = s.get(key);
        if (node.kind == YamlNode.Kind.SCALAR) {
            final String ref = node.text;
            switch (ref) {
                case "black":
                    return new SingleColor(Color.BLACK);
                case "white":
                    return new SingleColor(Color.WHITE);
                default:
                    break;
            }
            final Shader known = made.get(ref);
            if (known != null)
                return known;
            final YamlNode def = nodes.get(ref);
            if (def == null)
                throw s.error(node, key, "no material is named '" + ref + "'" + Nearest.suggestion(ref, names()), null);
            if (!resolving.add(ref))
                throw s.error(node, key, "material '" + ref + "' refers to itself", null);
            final Shader shader = define(new Section(file, "materials." + ref, def, materialKeys()));
            resolving.remove(ref);
            made.put(ref, shader);
            return shader;
        }
        return define(new Section(file, s.qualified(key), node, materialKeys()));
    }

    /** The names a material may be referred to by: the predefined and the file's, in order. */
    private List<String> names() {
        final List<String> names = new ArrayList<>(List.of("black", "white"));
        names.addAll(new TreeSet<>(nodes.keySet()));
        return names;
    }

    private static String[] materialKeys() {
        return SceneKinds.materialKeys().toArray(String[]::new);
    }

    private Shader define(final Section m) {
        try {
            final List<MaterialKind> kinds = SceneKinds.MATERIALS.stream().filter(k -> m.has(k.key())).toList();
            if (kinds.size() != 1)
                throw m.error(m.node, "", "a material needs exactly one of " + String.join(", ", SceneKinds.materialKeys())
                        + "; found " + (kinds.isEmpty() ? "none"
                                : String.join(", ", kinds.stream().map(MaterialKind::key).toList())), null);
            final Shader shader = kinds.get(0).read(m, this);
            m.done();
            return shader;
        } catch (final UnsupportedOperationException e) {
            throw m.error(m.node, "", e.getMessage(), e);
        } catch (final IllegalArgumentException e) {
            if (e instanceof SceneFileException)
                throw e;
            throw m.error(m.node, "", e.getMessage(), e);
        }
    }
}
