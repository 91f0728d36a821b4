package raytracer.scene;

import java.io.BufferedInputStream;
import java.io.FileInputStream;
import java.io.FileNotFoundException;
import java.io.InputStream;

import raytracer.math.Vec3;
import raytracer.mesh.ObjParser;
import raytracer.mesh.TriangleMesh;

/** Where the model in the bunny's place comes from: an OBJ file, the bundled model, or a mesh in memory. */
public abstract class ModelSource {

    private ModelSource() {
    }

    /** How the model is named in reports. */
    public abstract String name();

    /** The model as a flat mesh, each vertex v placed at v·scale + translate, and the faces skipped. */
    public abstract ObjParser.Result mesh(float scale, Vec3 translate) throws FileNotFoundException;

    public static ModelSource file(final String path) {
        return new Obj(path) {
            @Override
            InputStream open() throws FileNotFoundException {
                return new BufferedInputStream(new FileInputStream(path), 1 << 16);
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

    }
}
