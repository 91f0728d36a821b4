package raytracer.primitive;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.GeometrySink;
import raytracer.geom.TriangleHit;
import raytracer.kernel.ShapeBounds;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.mesh.TriangleMesh;

/**
 * A whole triangle mesh as one primitive: each flat triangle behaves exactly like the course's
 * triangle of the same vertices (same test, normal, point and texture coordinates; [tmin, tmax]
 * bounds the distance, as {@link FlatPrimitive#hitWithin} does), without an
 * object per triangle; a triangle with corner normals is shaded smooth (its hit's normal is their
 * interpolation), and one with corner texture coordinates (an OBJ file's vt) reports their
 * interpolation as its hit's {@code getUV()} instead of the barycentric ones. Of triangles hit at
 * the same distance, the one the course's BVH of the mesh tries first wins, as it would there. Put
 * it in a {@code StandardObj} with a shader. Its own {@link #hit}
 * searches a tree built on first use; a compiled scene copies its triangles instead.
 */
public final class MeshPrimitive implements FlatPrimitive {

    private final TriangleMesh mesh;
    private final BBox bbox;
    private volatile MeshSearch search;

    public MeshPrimitive(final TriangleMesh mesh) {
        this.mesh = mesh;
        this.bbox = mesh.triangleCount() == 0 ? BBox.EMPTY : box(mesh);
    }

    /** The box around its triangles' boxes, each as every search boxes a triangle ({@link ShapeBounds}). */
    private static BBox box(final TriangleMesh mesh) {
        final float[] b = { Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY,
                Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY };
        final float[] vertices = new float[9], box = new float[6];
        for (int t = 0; t < mesh.triangleCount(); t++) {
            mesh.vertices(t, vertices);
            ShapeBounds.triangle(vertices, 0, box, 0);
            for (int k = 0; k < 3; k++) {
                b[k] = Math.min(b[k], box[k]);
                b[3 + k] = Math.max(b[3 + k], box[3 + k]);
            }
        }
        return BBox.create(new Point(b[0], b[1], b[2]), new Point(b[3], b[4], b[5]));
    }

    public TriangleMesh mesh() {
        return mesh;
    }

    @Override
    public BBox bbox() {
        return bbox;
    }

    @Override
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        MeshSearch s = search;
        if (s == null) {
            synchronized (this) {
                if (search == null)
                    search = new MeshSearch(this);
                s = search;
            }
        }
        return s.hit(ray, obj, tmin, tmax);
    }

    @Override
    public void flatten(final GeometrySink sink) {
        final float[] v = new float[9];
        for (int t = 0; t < mesh.triangleCount(); t++) {
            mesh.vertices(t, v);
            sink.triangle(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        }
    }

    @Override
    public Hit hitAt(final Ray ray, final Obj obj, final int part, final float t, final float u, final float v) {
        final int a = 3 * mesh.corner(part, 0), b = 3 * mesh.corner(part, 1), c = 3 * mesh.corner(part, 2);
        final boolean smooth = mesh.isSmooth(part), textured = mesh.isTextured(part);
        return new TriangleHit(ray, obj, t, u, v, mesh.vertexArray(), a, b, c, smooth ? mesh.normalArray() : null,
                smooth ? 3 * mesh.cornerNormal(part, 0) : 0, smooth ? 3 * mesh.cornerNormal(part, 1) : 0,
                smooth ? 3 * mesh.cornerNormal(part, 2) : 0, textured ? mesh.textureArray() : null,
                textured ? 2 * mesh.cornerTexture(part, 0) : 0, textured ? 2 * mesh.cornerTexture(part, 1) : 0,
                textured ? 2 * mesh.cornerTexture(part, 2) : 0, part);
    }
}
