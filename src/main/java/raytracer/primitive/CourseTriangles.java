package raytracer.primitive;

import java.util.function.Function;
import java.util.function.IntFunction;

import raytracer.core.def.Accelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.Shader;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.math.Point;
import raytracer.mesh.TriangleMesh;

/**
 * A mesh the course's way: a {@code StandardObj} per triangle, in the mesh's order, made by
 * GeomFactory; a smooth-shaded or textured triangle, which the course's triangle cannot be, becomes
 * a mesh of its own with its corner normals and texture coordinates.
 */
public final class CourseTriangles {

    private CourseTriangles() {
    }

    /**
     * Adds each triangle t of the mesh to accel as a StandardObj with the shader shaderOf(t), its
     * triangle passed through form.
     */
    public static void add(final TriangleMesh mesh, final Accelerator accel, final IntFunction<Shader> shaderOf,
            final Function<FlatPrimitive, Primitive> form) {
        final Point[] points = new Point[mesh.vertexCount()];
        for (int v = 0; v < points.length; v++)
            points[v] = new Point(mesh.coordinate(v, 0), mesh.coordinate(v, 1), mesh.coordinate(v, 2));
        for (int t = 0; t < mesh.triangleCount(); t++)
            accel.add(new StandardObj(form.apply(mesh.isSmooth(t) || mesh.isTextured(t) ? new MeshPrimitive(alone(mesh, t))
                    : (FlatPrimitive) GeomFactory.createTriangle(points[mesh.corner(t, 0)], points[mesh.corner(t, 1)],
                            points[mesh.corner(t, 2)])), shaderOf.apply(t)));
    }

    /** Triangle t of the mesh as a mesh of its own, with its corner normals and texture coordinates. */
    private static TriangleMesh alone(final TriangleMesh mesh, final int t) {
        final boolean smooth = mesh.isSmooth(t), textured = mesh.isTextured(t);
        final float[] vertices = new float[9], normals = new float[smooth ? 9 : 0], textures = new float[textured ? 6 : 0];
        final float[] allNormals = mesh.normalArray(), allTextures = mesh.textureArray();
        for (int c = 0; c < 3; c++) {
            for (int k = 0; k < 3; k++) {
                vertices[3 * c + k] = mesh.coordinate(mesh.corner(t, c), k);
                if (smooth)
                    normals[3 * c + k] = allNormals[3 * mesh.cornerNormal(t, c) + k];
            }
            if (textured)
                for (int k = 0; k < 2; k++)
                    textures[2 * c + k] = allTextures[2 * mesh.cornerTexture(t, c) + k];
        }
        final int[] corners = { 0, 1, 2 }, none = {};
        return new TriangleMesh(vertices, corners, normals, smooth ? corners : none, textures, textured ? corners : none);
    }
}
