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

import raytracer.math.Vec3;
import raytracer.mesh.ObjParser;
import raytracer.mesh.ObjWriter;
import raytracer.mesh.TriangleMesh;

/** Where the model in the bunny's place comes from: an OBJ file, the bundled model, or a mesh in memory. */
public abstract class ModelSource {

    private ModelSource() {
    }

    /** How the model is named in reports. */
    public abstract String name();

    /** The model as a flat mesh, each vertex v placed at v·scale + translate, and the faces skipped. */
    public abstract ObjParser.Result mesh(float scale, Vec3 translate) throws FileNotFoundException;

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

    public static ModelSource file(final String path) {
        return new Obj(path) {
            @Override
            InputStream open() throws FileNotFoundException {
                return new BufferedInputStream(new FileInputStream(path), 1 << 16);
            }

            @Override
            public OnDisk onDisk() {
                return new OnDisk(Path.of(path), false);
            }
        };
    }

    public static ModelSource bundled() {
        return new Obj(CourseScene.BUNDLED_MODEL + " (bundled)") {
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
                return OnDisk.written(out -> {
                    final Writer w = new OutputStreamWriter(out, StandardCharsets.US_ASCII);
                    ObjWriter.write(mesh, name, w);
                    w.flush();
                });
            }

        };
    }

    /** An OBJ input, read by the flat parser, its errors naming the input. */
    private abstract static class Obj extends ModelSource {
        private final String name;

        Obj(final String name) {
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
