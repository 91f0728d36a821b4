package raytracer.mesh;

/**
 * An indexed triangle mesh in flat arrays: vertex i at {@code vertices[3i..3i+2]}, triangle j with
 * vertex indices {@code triangles[3j..3j+2]} (0-based).
 */
public final class TriangleMesh {

    private final float[] vertices;
    private final int[] triangles;

    public TriangleMesh(final float[] vertices, final int[] triangles) {
        if (vertices.length % 3 != 0 || triangles.length % 3 != 0)
            throw new IllegalArgumentException("mesh arrays must hold whole triples, got " + vertices.length
                    + " vertex and " + triangles.length + " index values");
        for (final int index : triangles)
            if (index < 0 || index >= vertices.length / 3)
                throw new IllegalArgumentException("vertex index " + index + " is outside the mesh's "
                        + vertices.length / 3 + " vertices");
        this.vertices = vertices;
        this.triangles = triangles;
    }

    public int vertexCount() {
        return vertices.length / 3;
    }

    public int triangleCount() {
        return triangles.length / 3;
    }

    /** The vertex array itself, vertex v at 3v: for hits that read it. Must not be changed. */
    float[] vertexArray() {
        return vertices;
    }

    /** Coordinate k (0 = x, 1 = y, 2 = z) of vertex v. */
    public float coordinate(final int v, final int k) {
        return vertices[3 * v + k];
    }

    /** This mesh with every vertex v moved to v·scale + (tx, ty, tz); the triangles are shared. */
    public TriangleMesh transformed(final float scale, final float tx, final float ty, final float tz) {
        final float[] moved = new float[vertices.length];
        for (int i = 0; i < moved.length; i += 3) {
            moved[i] = vertices[i] * scale + tx;
            moved[i + 1] = vertices[i + 1] * scale + ty;
            moved[i + 2] = vertices[i + 2] * scale + tz;
        }
        return new TriangleMesh(moved, triangles, true);
    }

    private TriangleMesh(final float[] vertices, final int[] triangles, final boolean checked) {
        this.vertices = vertices;
        this.triangles = triangles;
    }

    /** Vertex index c (0, 1, 2) of triangle t. */
    public int corner(final int t, final int c) {
        return triangles[3 * t + c];
    }
}
