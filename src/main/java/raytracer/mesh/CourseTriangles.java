package raytracer.mesh;

import java.util.function.Function;

import raytracer.core.def.Accelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.Shader;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.math.Point;

/** A mesh the course's way: a {@code StandardObj} per triangle, made by GeomFactory, in the mesh's order. */
public final class CourseTriangles {

    private CourseTriangles() {
    }

    /** Adds each triangle of the mesh to accel as a StandardObj with the shader, its triangle passed through form. */
    public static void add(final TriangleMesh mesh, final Accelerator accel, final Shader shader,
            final Function<FlatPrimitive, Primitive> form) {
        final Point[] points = new Point[mesh.vertexCount()];
        for (int v = 0; v < points.length; v++)
            points[v] = new Point(mesh.coordinate(v, 0), mesh.coordinate(v, 1), mesh.coordinate(v, 2));
        for (int t = 0; t < mesh.triangleCount(); t++)
            accel.add(new StandardObj(form.apply((FlatPrimitive) GeomFactory.createTriangle(points[mesh.corner(t, 0)],
                    points[mesh.corner(t, 1)], points[mesh.corner(t, 2)])), shader));
    }
}
