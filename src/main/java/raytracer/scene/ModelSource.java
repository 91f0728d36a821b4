package raytracer.scene;

import java.io.BufferedInputStream;
import java.io.FileInputStream;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;

import raytracer.core.OBJReader;
import raytracer.core.Shader;
import raytracer.core.def.Accelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.GeomFactory;
import raytracer.math.Point;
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
    abstract ObjParser.Result mesh(float scale, Vec3 translate) throws FileNotFoundException;

    /** Adds the model's triangles to the accelerator as the course does: a StandardObj per triangle. */
    abstract void addTriangles(Accelerator accel, Shader shader, float scale, Vec3 translate)
            throws FileNotFoundException;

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
            ObjParser.Result mesh(final float scale, final Vec3 translate) {
                return new ObjParser.Result(mesh.transformed(scale, translate.x(), translate.y(), translate.z()), 0);
            }

            @Override
            void addTriangles(final Accelerator accel, final Shader shader, final float scale, final Vec3 translate) {
                final TriangleMesh m = mesh(scale, translate).mesh();
                final Point[] p = new Point[m.vertexCount()];
                for (int v = 0; v < p.length; v++)
                    p[v] = new Point(m.coordinate(v, 0), m.coordinate(v, 1), m.coordinate(v, 2));
                for (int t = 0; t < m.triangleCount(); t++)
                    accel.add(new StandardObj(
                            GeomFactory.createTriangle(p[m.corner(t, 0)], p[m.corner(t, 1)], p[m.corner(t, 2)]), shader));
            }
        };
    }

    /** An OBJ input, read with the course's OBJReader or the flat parser; both report errors alike. */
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
        ObjParser.Result mesh(final float scale, final Vec3 translate) throws FileNotFoundException {
            try (InputStream in = open()) {
                return ObjParser.read(in, name, scale, translate.x(), translate.y(), translate.z());
            } catch (final FileNotFoundException e) {
                throw e;
            } catch (final IOException e) {
                throw new UncheckedIOException(name + ": cannot be read: " + e.getMessage(), e);
            }
        }

        @Override
        void addTriangles(final Accelerator accel, final Shader shader, final float scale, final Vec3 translate)
                throws FileNotFoundException {
            try (InputStream in = open()) {
                OBJReader.read(in, accel, shader, scale, translate);
            } catch (final FileNotFoundException e) {
                throw e;
            } catch (final IOException e) {
                throw new UncheckedIOException(name + ": cannot be read: " + e.getMessage(), e);
            }
        }
    }
}
