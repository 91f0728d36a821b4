package raytracer.scene;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import raytracer.core.Shader;
import raytracer.image.TextureImage;
import raytracer.obj.MaterialUse;
import raytracer.obj.MtlParser;
import raytracer.primitive.FaceMaterials;

/**
 * A model's own materials: the MTL libraries its OBJ file names ({@code mtllib}, relative to the
 * OBJ file), their materials as the project's Phong ({@link MtlShaders}) with their {@code map_Kd}
 * images (relative to the library, or else to the OBJ file, or else by their bare name beside the
 * library), given to the faces that {@code usemtl} them. Whatever is missing (a library, a
 * material, an image) is a warning naming it, and the faces it would have coloured take the
 * default shader; a library that cannot be parsed is an error naming its line.
 */
public final class ModelMaterials {

    /** At most this many warnings of one kind are listed, then how many more there are. */
    private static final int LISTED = 3;

    private final Shader shader;
    private final List<Shader> shaders;
    private final int[] ofTriangle;
    private final List<String> warnings, description;

    private ModelMaterials(final Shader shader, final List<Shader> shaders, final int[] ofTriangle,
            final List<String> warnings, final List<String> description) {
        this.shader = shader;
        this.shaders = shaders;
        this.ofTriangle = ofTriangle;
        this.warnings = List.copyOf(warnings);
        this.description = List.copyOf(description);
    }

    /** Every triangle shaded by the one shader. */
    public static ModelMaterials none(final Shader shader) {
        return new ModelMaterials(shader, List.of(shader), null, List.of(), List.of());
    }

    /**
     * The materials the OBJ file at objFile (named objName in messages) asks for, the default shader
     * where it asks for none or for what is missing.
     *
     * @throws raytracer.obj.ObjSyntaxException if a library cannot be parsed
     */
    public static ModelMaterials read(final Path objFile, final String objName, final MaterialUse use,
            final Shader fallback) {
        if (!use.any())
            return none(fallback);
        return new Reading(objFile, objName, use, fallback).materials();
    }

    /** The shader of the whole mesh: one shader, or a shader per face group ({@link FaceMaterials}). */
    public Shader shader() {
        return shader;
    }

    /** The shader of triangle t. */
    public Shader of(final int t) {
        return ofTriangle == null ? shader : shaders.get(ofTriangle[t]);
    }

    /** What the user should know: what is missing and left out, each naming its file. */
    public List<String> warnings() {
        return warnings;
    }

    /** The libraries and materials, a line each, for a report; empty for a model without. */
    public List<String> description() {
        return description;
    }

    /** The reading of one model's materials, warnings collected on the way. */
    private static final class Reading {
        private final Path objDir;
        private final String objName;
        private final MaterialUse use;
        private final Shader fallback;
        private final List<String> warnings = new ArrayList<>(), description = new ArrayList<>();
        /** Every material of the libraries, first definition of a name first, with its library. */
        private final Map<String, Defined> defined = new LinkedHashMap<>();
        private final Map<Path, TextureImage> images = new HashMap<>();
        /** Each textured material's image, null where it is missing. */
        private final Map<String, TextureImage> textures = new HashMap<>();
        private final List<String> missingNames = new ArrayList<>(), missingImages = new ArrayList<>(),
                transparent = new ArrayList<>();
        private final List<String> libraries = new ArrayList<>();
        private boolean anyLibraryMissing;

        private record Defined(MtlParser.Material material, Path dir, String library) {
        }

        Reading(final Path objFile, final String objName, final MaterialUse use, final Shader fallback) {
            this.objDir = objFile.toAbsolutePath().getParent();
            this.objName = objName;
            this.use = use;
            this.fallback = fallback;
        }

        ModelMaterials materials() {
            for (final MaterialUse.Named library : use.libraries())
                for (final String name : libraryNames(library.name()))
                    library(name, library.line());
            final List<Shader> shaders = new ArrayList<>();
            shaders.add(fallback);
            for (final MaterialUse.Named used : use.names())
                shaders.add(shaderOf(used));
            final int[] ofTriangle = new int[use.ofTriangle().length];
            final int[] count = new int[shaders.size()];
            for (int t = 0; t < ofTriangle.length; t++)
                count[ofTriangle[t] = use.of(t) + 1]++;
            for (int i = 1; i < shaders.size(); i++)
                describe(use.names().get(i - 1).name(), count[i]);
            if (count[0] > 0 && count[0] < ofTriangle.length)
                description.add(MeshStats.count(count[0], "triangle", "triangles") + " without a material: the default");
            if (use.libraries().isEmpty())
                warnings.add(objName + ": usemtl names materials (" + listed(use.names().stream().map(n -> "'"
                        + n.name() + "'").toList()) + ") but the file names no material library (mtllib); the model "
                        + "renders in the default colour");
            warn(missingNames, "names no material of " + (libraries.isEmpty() ? "a library" : String.join(", ", libraries))
                    + "; its faces render in the default colour", "materials it uses are not defined either");
            warn(missingImages, "does not exist; the material renders in the default colour", "textures are missing too");
            warn(transparent, "", "materials are transparent too");
            // One shader for every face (one material, or all of them missing) needs no choice by face.
            Shader only = null;
            boolean one = true;
            for (int i = 0; i < count.length; i++)
                if (count[i] > 0) {
                    one &= only == null || only == shaders.get(i);
                    only = shaders.get(i);
                }
            final Shader shader = !one ? new FaceMaterials(shaders, ofTriangle) : only != null ? only : fallback;
            return new ModelMaterials(shader, shaders, ofTriangle, warnings, description);
        }

        /**
         * The file names of an mtllib statement: the whole of it where that is a file (names with
         * blanks), else its words (several libraries).
         */
        private List<String> libraryNames(final String written) {
            if (written.isEmpty())
                return List.of();
            if (Files.isRegularFile(resolve(objDir, written)))
                return List.of(written);
            return List.of(written.split("\\s+"));
        }

        private void library(final String name, final int line) {
            final Path file = resolve(objDir, name);
            final String shown = shown(name);
            libraries.add(shown);
            final byte[] bytes;
            try {
                if (Files.isDirectory(file))
                    throw new IOException("is a directory");
                bytes = Files.readAllBytes(file);
            } catch (final NoSuchFileException e) {
                missingLibrary(line, shown, "does not exist");
                return;
            } catch (final IOException e) {
                missingLibrary(line, shown, e.getMessage() != null && e.getMessage().startsWith("is ") ? e.getMessage()
                        : "cannot be read (" + e.getClass().getSimpleName() + ")");
                return;
            }
            final MtlParser.Result read = MtlParser.read(bytes, shown);
            for (final MtlParser.Material m : read.materials())
                defined.putIfAbsent(m.name(), new Defined(m, file.getParent(), shown));
            if (!read.ignored().isEmpty())
                warnings.add(shown + ": ignored " + read.describeIgnored() + " (only Kd, Ka, Ks, Ns, d, illum and "
                        + "map_Kd's image are rendered)");
        }

        private void missingLibrary(final int line, final String shown, final String why) {
            anyLibraryMissing = true;
            warnings.add(objName + ":" + line + ": the material library " + shown + " " + why + "; "
                    + (use.libraries().size() == 1 ? "the model renders" : "its materials render")
                    + " in the default colour");
        }

        private Shader shaderOf(final MaterialUse.Named used) {
            final Defined d = defined.get(used.name());
            if (d == null) {
                // A missing library, or none at all, is said once: its materials may be the ones missing.
                if (!anyLibraryMissing && !use.libraries().isEmpty())
                    missingNames.add(objName + ":" + used.line() + ": usemtl '" + used.name() + "'");
                return fallback;
            }
            final MtlParser.Material m = d.material();
            if (m.dissolve() < 1)
                transparent.add(d.library() + ":" + m.line() + ": material '" + m.name() + "' " + (m.dissolve() == 0
                        ? "has d 0 (or Tr 1), wholly transparent, which some exporters write for opaque: it renders opaque"
                        : "is transparent (d " + number(m.dissolve()) + "), which is not rendered: it renders opaque"));
            if (m.texture() == null)
                return MtlShaders.of(m, null);
            final TextureImage image = image(m.texture(), d);
            textures.put(m.name(), image);
            return image == null ? fallback : MtlShaders.of(m, image);
        }

        /** The material's map_Kd image, or null (with a warning) where it is missing or no image. */
        private TextureImage image(final MaterialUse.Named texture, final Defined d) {
            final String written = texture.name().replace('\\', '/');
            final String bare = written.substring(written.lastIndexOf('/') + 1);
            Path file = null;
            for (final Path candidate : List.of(resolve(d.dir(), written), resolve(objDir, written),
                    resolve(d.dir(), bare)))
                if (file == null && Files.isRegularFile(candidate))
                    file = candidate.toAbsolutePath().normalize();
            final String shown = d.library() + ":" + texture.line() + ": the texture " + texture.name() + " of material '"
                    + d.material().name() + "'";
            if (file == null && Files.isDirectory(resolve(d.dir(), written))) {
                warnings.add(shown + " is a directory, not an image; the material renders in the default colour");
                return null;
            }
            if (file == null) {
                missingImages.add(shown);
                return null;
            }
            final TextureImage known = images.get(file);
            if (known != null)
                return known;
            try {
                final TextureImage image = TextureImage.read(file, bare);
                images.put(file, image);
                return image;
            } catch (final IOException e) {
                warnings.add(shown + " " + (e.getMessage() == null ? "cannot be read" : e.getMessage())
                        + "; the material renders in the default colour");
                return null;
            } catch (final RuntimeException e) {
                // ImageIO's decoders throw unchecked exceptions on some broken files.
                warnings.add(shown + " is not an image that can be read (" + e.getClass().getSimpleName()
                        + "); the material renders in the default colour");
                return null;
            }
        }

        private void describe(final String name, final int triangles) {
            final Defined d = defined.get(name);
            final StringBuilder b = new StringBuilder("material '" + name + "' on "
                    + MeshStats.count(triangles, "triangle", "triangles") + ": ");
            if (d == null) {
                description.add(b.append("not defined, the default").toString());
                return;
            }
            final MtlParser.Material m = d.material();
            b.append(d.library()).append(", Kd ").append(m.kd() == null ? "none" : triple(m.kd()));
            if (m.ks() != null)
                b.append(", Ks ").append(triple(m.ks()));
            if (!Float.isNaN(m.ns()))
                b.append(", Ns ").append(number(m.ns()));
            if (m.texture() != null) {
                final TextureImage image = textures.get(name);
                b.append(", texture ").append(m.texture().name())
                        .append(image == null ? " (missing: the default)" : " (" + image.width() + "x" + image.height() + ")");
            }
            description.add(b.toString());
        }

        private void warn(final List<String> each, final String problem, final String more) {
            for (int i = 0; i < Math.min(each.size(), LISTED); i++)
                warnings.add(problem.isEmpty() ? each.get(i) : each.get(i) + " " + problem);
            if (each.size() > LISTED)
                warnings.add(objName + ": " + (each.size() - LISTED) + " more " + more);
        }

        /** A name as the user would write it: beside the OBJ file's name as they gave it. */
        private String shown(final String name) {
            final Path parent = Path.of(objName).getParent();
            return (parent == null ? Path.of(name) : parent.resolve(name)).normalize().toString();
        }
    }

    private static Path resolve(final Path dir, final String name) {
        return dir.resolve(name.replace('\\', '/'));
    }

    private static String listed(final List<String> items) {
        return items.size() <= LISTED ? String.join(", ", items)
                : String.join(", ", items.subList(0, LISTED)) + " and " + (items.size() - LISTED) + " more";
    }

    private static String triple(final float[] c) {
        return c[0] == c[1] && c[1] == c[2] ? number(c[0]) : number(c[0]) + " " + number(c[1]) + " " + number(c[2]);
    }

    private static String number(final float f) {
        return f == Math.rint(f) ? String.valueOf((long) f) : String.format(Locale.ROOT, "%s", f);
    }
}
