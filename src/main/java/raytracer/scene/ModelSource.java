package raytracer.scene;

import java.io.BufferedInputStream;
import java.io.FileInputStream;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import raytracer.core.Shader;
import raytracer.math.Vec3;
import raytracer.mesh.TriangleMesh;
import raytracer.obj.MaterialUse;
import raytracer.obj.ObjParser;
import raytracer.obj.ObjWriter;

/** Where the model in the bunny's place comes from: an OBJ file, the bundled model, or a mesh in memory. */
public abstract class ModelSource {

    private ModelSource() {
    }

    /** How the model is named in reports. */
    public abstract String name();

    /** The model as a flat mesh, each vertex v placed at v·scale + translate, and the faces skipped. */
    public abstract ObjParser.Result mesh(float scale, Vec3 translate) throws FileNotFoundException;

    /**
     * The materials the model's file asks for ({@code mtllib}, {@code usemtl}), as read, fallback where
     * it asks for none or for what is missing; a model that is no file of its own has none.
     */
    public ModelMaterials materials(final MaterialUse use, final Shader fallback) {
        return ModelMaterials.none(fallback);
    }

    /**
     * The model as an OBJ file on disk, for a reader that takes a file name (a student's OBJReader):
     * the file itself, or a temporary copy that {@link OnDisk#close()} deletes.
     */
    public abstract OnDisk onDisk() throws IOException;

    /** A model's OBJ file on disk while it is open. */
    public static final class OnDisk implements AutoCloseable {
        private final Path path;
        private final boolean temporary;

        private OnDisk(final Path path, final boolean temporary) {
            this.path = path;
            this.temporary = temporary;
        }

        /** A temporary OBJ file that the given writer fills. */
        static OnDisk written(final WriteObj writer) throws IOException {
            final Path file = Files.createTempFile("raytracer-model-", ".obj");
            try (OutputStream out = Files.newOutputStream(file)) {
                writer.write(out);
            } catch (final IOException | RuntimeException e) {
                Files.deleteIfExists(file);
                throw e;
            }
            return new OnDisk(file, true);
        }

        public String path() {
            return path.toString();
        }

        @Override
        public void close() throws IOException {
            if (temporary)
                Files.deleteIfExists(path);
        }
    }

    /** Writes an OBJ file's bytes. */
    interface WriteObj {
        void write(OutputStream out) throws IOException;
    }

    /** The OBJ file at path, named in messages without the ../ of its way there. */
    public static ModelSource file(final String path) {
        return new ObjText(Path.of(path).normalize().toString()) {
            @Override
            InputStream open() throws FileNotFoundException {
                return new BufferedInputStream(new FileInputStream(path), 1 << 16);
            }

            @Override
            public OnDisk onDisk() {
                return new OnDisk(Path.of(path), false);
            }

            @Override
            public ModelMaterials materials(final MaterialUse use, final Shader fallback) {
                return ModelMaterials.read(Path.of(path), name(), use, fallback);
            }
        };
    }

    public static ModelSource bundled() {
        return new ObjText(CourseScene.BUNDLED_MODEL + " (bundled)") {
            @Override
            InputStream open() throws FileNotFoundException {
                final InputStream in = CourseScene.class.getResourceAsStream("/" + CourseScene.BUNDLED_MODEL);
                if (in == null)
                    throw new FileNotFoundException(
                            "the bundled model " + CourseScene.BUNDLED_MODEL + " is missing from the class path");
                return in;
            }
        };
    }

    /** A mesh made in code, in the model's own coordinates (before the scene's scale and translation). */
    public static ModelSource mesh(final String name, final TriangleMesh mesh) {
        return new ModelSource() {
            @Override
            public String name() {
                return name;
            }

            @Override
            public ObjParser.Result mesh(final float scale, final Vec3 translate) {
                return new ObjParser.Result(mesh.transformed(scale, translate.x(), translate.y(), translate.z()),
                        mesh.triangleCount(), 0);
            }

            @Override
            public OnDisk onDisk() throws IOException {
                return written(mesh, name);
            }

        };
    }

    /**
     * The course's bunny's box, in its file's units: its centre and its largest side (the bounds of the
     * course's bunny.obj, (-0.0944, 0.0333, -0.0587) .. (0.0608, 0.1870, 0.0617)).
     */
    private static final Vec3 BUNNY_CENTRE = new Vec3(-0.01680081f, 0.110152955f, 0.001482265f);
    private static final float BUNNY_SIDE = 0.15515922f;

    /**
     * The model framed as the bunny: scaled uniformly and moved so that its box has the bunny's centre
     * and largest side wherever the bunny's placement (scale, translate) would put the bunny.
     */
    public static ModelSource fittedToBunny(final ModelSource model) {
        return new Reworked(model) {
            @Override
            public String name() {
                return model.name() + " (fitted)";
            }

            @Override
            public ObjParser.Result mesh(final float scale, final Vec3 translate) throws FileNotFoundException {
                final ObjParser.Result read = model.mesh(1, Vec3.ZERO);
                final float[] b = read.mesh().bounds();
                final float side = Math.max(b[3] - b[0], Math.max(b[4] - b[1], b[5] - b[2]));
                // A model of no extent (one point) keeps its size.
                final float s = side > 0 ? scale * BUNNY_SIDE / side : scale;
                final Vec3 centre = BUNNY_CENTRE.scale(scale).add(translate);
                return read.placed(read.mesh().transformed(s, centre.x() - s * (b[0] + b[3]) / 2,
                        centre.y() - s * (b[1] + b[4]) / 2, centre.z() - s * (b[2] + b[5]) / 2));
            }
        };
    }

    /**
     * The model turned by the matrix (row by row, about its own origin: {@link raytracer.mesh.Orientation})
     * before anything else places it, as the command line's --up and --rotate turn it.
     */
    public static ModelSource turned(final ModelSource model, final double[] turn) {
        return new Reworked(model) {
            @Override
            public String name() {
                return model.name();
            }

            @Override
            public ObjParser.Result mesh(final float scale, final Vec3 translate) throws FileNotFoundException {
                final ObjParser.Result read = model.mesh(1, Vec3.ZERO);
                return read.placed(read.mesh().transformed(turn, 0, 0, 0).transformed(scale, translate.x(), translate.y(),
                        translate.z()));
            }
        };
    }

    /**
     * A model made from another's mesh: its materials are the other's, and a reader that takes a file
     * gets the mesh as it is here, in its own units (mesh(1, 0)), for the course's scale 25 and
     * translation (−3, 0, 0) to place it.
     */
    private abstract static class Reworked extends ModelSource {
        private final ModelSource model;

        Reworked(final ModelSource model) {
            this.model = model;
        }

        @Override
        public ModelMaterials materials(final MaterialUse use, final Shader fallback) {
            return model.materials(use, fallback);
        }

        @Override
        public OnDisk onDisk() throws IOException {
            return written(mesh(1, Vec3.ZERO).mesh(), name());
        }
    }

    /** A temporary OBJ file of the mesh. */
    private static OnDisk written(final TriangleMesh mesh, final String name) throws IOException {
        return OnDisk.written(out -> {
            final Writer w = new OutputStreamWriter(out, StandardCharsets.US_ASCII);
            ObjWriter.write(mesh, name, w);
            w.flush();
        });
    }

    /** An OBJ input, read by the flat parser, its errors naming the input. */
    private abstract static class ObjText extends ModelSource {
        private final String name;

        ObjText(final String name) {
            this.name = name;
        }

        abstract InputStream open() throws FileNotFoundException;

        @Override
        public String name() {
            return name;
        }

        @Override
        public ObjParser.Result mesh(final float scale, final Vec3 translate) throws FileNotFoundException {
            return ObjParser.read(this::open, name, true, scale, translate.x(), translate.y(), translate.z());
        }

        @Override
        public OnDisk onDisk() throws IOException {
            return OnDisk.written(out -> {
                try (InputStream in = open()) {
                    in.transferTo(out);
                }
            });
        }

    }
}
