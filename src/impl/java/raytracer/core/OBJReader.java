package raytracer.core;

import java.io.BufferedInputStream;
import java.io.FileInputStream;
import java.io.FileNotFoundException;
import java.io.InputStream;

import raytracer.core.def.Accelerator;
import raytracer.math.Vec3;
import raytracer.mesh.TriangleMesh;
import raytracer.obj.ObjParser;
import raytracer.obj.ObjSyntaxException;
import raytracer.primitive.CourseTriangles;
import raytracer.provenance.Own;

/**
 * Reads the triangles of an OBJ file into an accelerator, each as a {@link raytracer.core.def.StandardObj} with the
 * given shader. Vertex v is placed at v·scale + translate. The file is read completely first: if it
 * is broken, an {@link ObjSyntaxException} names the file (or "stream") and line, and nothing is
 * added to the accelerator.
 */
public class OBJReader implements Own {

    public OBJReader() {
    }

    public static void read(final String filename, final Accelerator accelerator, final Shader shader,
            final float scale, final Vec3 translate) throws FileNotFoundException {
        if (filename == null || filename.isEmpty())
            throw new IllegalArgumentException("the OBJ file name is " + (filename == null ? "null" : "empty"));
        checkArguments(accelerator, shader, scale, translate);
        addAll(ObjParser.read(() -> new BufferedInputStream(new FileInputStream(filename), 1 << 16), filename, false,
                scale, translate.x(), translate.y(), translate.z()).mesh(), accelerator, shader);
    }

    public static void read(final InputStream in, final Accelerator accelerator, final Shader shader,
            final float scale, final Vec3 translate) throws FileNotFoundException {
        if (in == null)
            throw new IllegalArgumentException("the OBJ input stream is null");
        checkArguments(accelerator, shader, scale, translate);
        addAll(ObjParser.parse(in, "stream", scale, translate.x(), translate.y(), translate.z()), accelerator,
                shader);
    }

    private static void checkArguments(final Accelerator accelerator, final Shader shader, final float scale,
            final Vec3 translate) {
        if (accelerator == null)
            throw new IllegalArgumentException("the accelerator to read the OBJ into is null");
        if (shader == null)
            throw new IllegalArgumentException("the shader for the OBJ's triangles is null");
        if (translate == null)
            throw new IllegalArgumentException("the OBJ translation is null");
        if (!translate.isFinite())
            throw new IllegalArgumentException("the OBJ translation " + translate + " is not finite");
        if (!Float.isFinite(scale))
            throw new IllegalArgumentException("the OBJ scale " + scale + " is not a finite number");
    }

    private static void addAll(final TriangleMesh mesh, final Accelerator accelerator, final Shader shader) {
        // The course's triangles are flat, with barycentric texture coordinates: the file's normals and
        // texture coordinates are not theirs to use.
        CourseTriangles.add(mesh.flat().untextured(), accelerator, triangle -> shader, triangle -> triangle);
    }
}
