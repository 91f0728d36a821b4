package raytracer.mesh;

import java.util.Arrays;

/**
 * An indexed triangle mesh in flat arrays: vertex i at {@code vertices[3i..3i+2]}, triangle j with
 * vertex indices {@code triangles[3j..3j+2]} (0-based). It may carry normals for smooth shading:
 * normal k at {@code normals[3k..3k+2]}, corner c of triangle j using normal
 * {@code cornerNormals[3j+c]}; a triangle with a corner of index −1 is shaded flat. It may carry
 * texture coordinates likewise: (u, v) k at {@code textures[2k..2k+1]}, corner c of triangle j
 * using {@code cornerTextures[3j+c]}; a triangle with a corner of index −1 has the course's
 * barycentric coordinates instead.
 */
public final class TriangleMesh {

    private static final int[] NONE = new int[0];

    private final float[] vertices;
    private final int[] triangles;
    private final float[] normals;
    private final int[] cornerNormals;
    private final float[] textures;
    private final int[] cornerTextures;

    public TriangleMesh(final float[] vertices, final int[] triangles) {
        this(vertices, triangles, new float[0], NONE);
    }

    /** A mesh with normals; cornerNormals is empty (no normals at all) or has an index (or −1) per corner. */
    public TriangleMesh(final float[] vertices, final int[] triangles, final float[] normals, final int[] cornerNormals) {
        this(vertices, triangles, normals, cornerNormals, new float[0], NONE);
    }

    /**
     * A mesh with normals and texture coordinates; cornerNormals and cornerTextures are each empty
     * (none at all) or have an index (or −1) per corner.
     */
    public TriangleMesh(final float[] vertices, final int[] triangles, final float[] normals, final int[] cornerNormals,
            final float[] textures, final int[] cornerTextures) {
        if (vertices.length % 3 != 0 || triangles.length % 3 != 0 || normals.length % 3 != 0)
            throw new IllegalArgumentException("mesh arrays must hold whole triples, got " + vertices.length
                    + " vertex, " + triangles.length + " index and " + normals.length + " normal values");
        for (final int index : triangles)
            if (index < 0 || index >= vertices.length / 3)
                throw new IllegalArgumentException("vertex index " + index + " is outside the mesh's "
                        + vertices.length / 3 + " vertices");
        if (cornerNormals.length != 0 && cornerNormals.length != triangles.length)
            throw new IllegalArgumentException(triangles.length + " corners need as many normal indices, got "
                    + cornerNormals.length);
        for (final int index : cornerNormals)
            if (index < -1 || index >= normals.length / 3)
                throw new IllegalArgumentException("normal index " + index + " is outside the mesh's "
                        + normals.length / 3 + " normals");
        if (textures.length % 2 != 0)
            throw new IllegalArgumentException("texture coordinates come in pairs, got " + textures.length + " values");
        if (cornerTextures.length != 0 && cornerTextures.length != triangles.length)
            throw new IllegalArgumentException(triangles.length + " corners need as many texture indices, got "
                    + cornerTextures.length);
        for (final int index : cornerTextures)
            if (index < -1 || index >= textures.length / 2)
                throw new IllegalArgumentException("texture coordinate index " + index + " is outside the mesh's "
                        + textures.length / 2 + " texture coordinates");
        this.vertices = vertices;
        this.triangles = triangles;
        this.normals = normals;
        this.cornerNormals = cornerNormals;
        this.textures = textures;
        this.cornerTextures = cornerTextures;
    }

    /** This mesh's triangles and texture coordinates with other vertices and normals, unchecked. */
    private TriangleMesh with(final float[] vertices, final float[] normals, final int[] cornerNormals) {
        return new TriangleMesh(this, vertices, normals, cornerNormals);
    }

    private TriangleMesh(final TriangleMesh mesh, final float[] vertices, final float[] normals,
            final int[] cornerNormals) {
        this.vertices = vertices;
        this.triangles = mesh.triangles;
        this.normals = normals;
        this.cornerNormals = cornerNormals;
        this.textures = mesh.textures;
        this.cornerTextures = mesh.cornerTextures;
    }

    public int vertexCount() {
        return vertices.length / 3;
    }

    public int triangleCount() {
        return triangles.length / 3;
    }

    /** The vertex array itself, vertex v at 3v: for hits that read it. Must not be changed. */
    public float[] vertexArray() {
        return vertices;
    }

    /** The normal array itself, normal k at 3k: for hits that read it. Must not be changed. */
    public float[] normalArray() {
        return normals;
    }

    /** A copy of the normals, normal k at 3k. */
    public float[] normals() {
        return normals.clone();
    }

    /** Coordinate k (0 = x, 1 = y, 2 = z) of vertex v. */
    public float coordinate(final int v, final int k) {
        return vertices[3 * v + k];
    }

    /** Vertex index c (0, 1, 2) of triangle t. */
    public int corner(final int t, final int c) {
        return triangles[3 * t + c];
    }

    /** Triangle t's vertices a, b, c, 9 floats, into v[0..8]. */
    public void vertices(final int t, final float[] v) {
        for (int c = 0; c < 3; c++)
            System.arraycopy(vertices, 3 * triangles[3 * t + c], v, 3 * c, 3);
    }

    /** The box around the vertices: min x, y, z, max x, y, z (min above max without vertices). */
    public float[] bounds() {
        final float[] b = { Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY,
                Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY };
        for (int i = 0; i < vertices.length; i += 3)
            for (int k = 0; k < 3; k++) {
                b[k] = Math.min(b[k], vertices[i + k]);
                b[3 + k] = Math.max(b[3 + k], vertices[i + k]);
            }
        return b;
    }

    /** The texture coordinate array itself, (u, v) k at 2k: for hits that read it. Must not be changed. */
    public float[] textureArray() {
        return textures;
    }

    /** A copy of the texture coordinates, (u, v) k at 2k. */
    public float[] textureCoordinates() {
        return textures.clone();
    }

    /** Whether triangle t has texture coordinates at each corner. */
    public boolean isTextured(final int t) {
        return cornerTextures.length != 0 && cornerTextures[3 * t] >= 0 && cornerTextures[3 * t + 1] >= 0
                && cornerTextures[3 * t + 2] >= 0;
    }

    /** The texture coordinate index of corner c of triangle t, or −1. */
    public int cornerTexture(final int t, final int c) {
        return cornerTextures.length == 0 ? -1 : cornerTextures[3 * t + c];
    }

    /** How many triangles have texture coordinates at each corner. */
    public int texturedTriangles() {
        int n = 0;
        for (int t = 0; t < triangleCount(); t++)
            if (isTextured(t))
                n++;
        return n;
    }

    /** Whether some triangle has a normal at each of its corners. */
    public boolean hasNormals() {
        for (int t = 0; t < triangleCount(); t++)
            if (isSmooth(t))
                return true;
        return false;
    }

    /** Whether triangle t is shaded smooth: it has a normal at each corner. */
    public boolean isSmooth(final int t) {
        return cornerNormals.length != 0 && cornerNormals[3 * t] >= 0 && cornerNormals[3 * t + 1] >= 0
                && cornerNormals[3 * t + 2] >= 0;
    }

    /** The normal index of corner c of triangle t, or −1. */
    public int cornerNormal(final int t, final int c) {
        return cornerNormals.length == 0 ? -1 : cornerNormals[3 * t + c];
    }

    /** This mesh with every vertex v moved to v·scale + (tx, ty, tz); the normals follow the scale's sign. */
    public TriangleMesh transformed(final float scale, final float tx, final float ty, final float tz) {
        final float[] moved = new float[vertices.length];
        for (int i = 0; i < moved.length; i += 3) {
            moved[i] = vertices[i] * scale + tx;
            moved[i + 1] = vertices[i + 1] * scale + ty;
            moved[i + 2] = vertices[i + 2] * scale + tz;
        }
        final float[] turned = scale < 0 ? negated(normals) : normals;
        return with(moved, turned, cornerNormals);
    }

    /**
     * This mesh with every vertex v moved to m·v + (tx, ty, tz), m a 3 × 3 matrix row by row (a
     * rotation, a scale per axis, or both); the normals are turned by m's inverse transpose and
     * normalised, as directions perpendicular to the surface turn.
     *
     * @throws IllegalArgumentException if m is singular (it would flatten the mesh)
     */
    public TriangleMesh transformed(final double[] m, final float tx, final float ty, final float tz) {
        final double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
                + m[2] * (m[3] * m[7] - m[4] * m[6]);
        if (!(Math.abs(det) > 0) || !Double.isFinite(det))
            throw new IllegalArgumentException("the transformation flattens the mesh (its determinant is " + det + ")");
        final float[] moved = new float[vertices.length];
        for (int i = 0; i < moved.length; i += 3) {
            final double x = vertices[i], y = vertices[i + 1], z = vertices[i + 2];
            moved[i] = (float) (m[0] * x + m[1] * y + m[2] * z) + tx;
            moved[i + 1] = (float) (m[3] * x + m[4] * y + m[5] * z) + ty;
            moved[i + 2] = (float) (m[6] * x + m[7] * y + m[8] * z) + tz;
        }
        // The inverse transpose is the cofactor matrix over the determinant.
        final double[] c = { m[4] * m[8] - m[5] * m[7], m[5] * m[6] - m[3] * m[8], m[3] * m[7] - m[4] * m[6],
                m[2] * m[7] - m[1] * m[8], m[0] * m[8] - m[2] * m[6], m[1] * m[6] - m[0] * m[7],
                m[1] * m[5] - m[2] * m[4], m[2] * m[3] - m[0] * m[5], m[0] * m[4] - m[1] * m[3] };
        final float[] turned = new float[normals.length];
        for (int i = 0; i < turned.length; i += 3) {
            final double x = normals[i], y = normals[i + 1], z = normals[i + 2];
            final double nx = (c[0] * x + c[1] * y + c[2] * z) / det, ny = (c[3] * x + c[4] * y + c[5] * z) / det,
                    nz = (c[6] * x + c[7] * y + c[8] * z) / det;
            final double length = Math.sqrt(nx * nx + ny * ny + nz * nz);
            turned[i] = (float) (nx / length);
            turned[i + 1] = (float) (ny / length);
            turned[i + 2] = (float) (nz / length);
        }
        return with(moved, turned, cornerNormals);
    }

    private static float[] negated(final float[] values) {
        final float[] n = new float[values.length];
        for (int i = 0; i < n.length; i++)
            n[i] = -values[i];
        return n;
    }

    /** This mesh shaded flat: without its normals. */
    public TriangleMesh flat() {
        return with(vertices, new float[0], NONE);
    }

    /** This mesh without its texture coordinates: every triangle's are the barycentric ones. */
    public TriangleMesh untextured() {
        return new TriangleMesh(vertices, triangles, normals, cornerNormals, new float[0], NONE);
    }

    /**
     * This mesh shaded smooth: its own normals where it has them; otherwise normals computed at the
     * vertices, the course's face normals of the triangles around each vertex weighted by their
     * angle there (Thürmer and Wüthrich 1998).
     */
    public TriangleMesh smooth() {
        if (hasNormals())
            return this;
        final double[] sum = new double[vertices.length];
        for (int t = 0; t < triangleCount(); t++) {
            final int a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
            // The course's face normal (c − a) × (b − a), so that it agrees with the flat shading's side.
            final double[] n = cross(sub(c, a), sub(b, a));
            final double length = Math.sqrt(dot(n, n));
            if (!(length > 0))
                continue;
            for (int k = 0; k < 3; k++)
                n[k] /= length;
            addWeighted(sum, a, n, angle(sub(b, a), sub(c, a)));
            addWeighted(sum, b, n, angle(sub(c, b), sub(a, b)));
            addWeighted(sum, c, n, angle(sub(a, c), sub(b, c)));
        }
        final float[] computed = new float[vertices.length];
        for (int v = 0; v < vertexCount(); v++) {
            final double length = Math.sqrt(sum[3 * v] * sum[3 * v] + sum[3 * v + 1] * sum[3 * v + 1]
                    + sum[3 * v + 2] * sum[3 * v + 2]);
            for (int k = 0; k < 3; k++)
                computed[3 * v + k] = length > 0 ? (float) (sum[3 * v + k] / length) : 0;
        }
        // A vertex whose faces cancel out (a fold) has no normal; its triangles stay flat.
        final int[] corners = Arrays.copyOf(triangles, triangles.length);
        for (int i = 0; i < corners.length; i++)
            if (computed[3 * corners[i]] == 0 && computed[3 * corners[i] + 1] == 0 && computed[3 * corners[i] + 2] == 0)
                corners[i] = -1;
        return with(vertices, computed, corners);
    }

    /**
     * This mesh shaded smooth within a crease angle: its own normals where it has them; otherwise, at
     * each corner, the angle-weighted mix of the face normals around its vertex that lie within
     * creaseDegrees of its own triangle's, so that edges sharper than that stay sharp (CAD models) and
     * gentler ones are rounded. 180 rounds every edge, as {@link #smooth()} does.
     */
    public TriangleMesh smooth(final double creaseDegrees) {
        if (hasNormals())
            return this;
        final int n = triangleCount();
        final double[] faces = new double[3 * n];
        final double[] weights = new double[3 * n];
        for (int t = 0; t < n; t++) {
            final int a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
            final double[] f = cross(sub(c, a), sub(b, a));
            final double length = Math.sqrt(dot(f, f));
            for (int k = 0; k < 3; k++)
                faces[3 * t + k] = length > 0 ? f[k] / length : 0;
            weights[3 * t] = angle(sub(b, a), sub(c, a));
            weights[3 * t + 1] = angle(sub(c, b), sub(a, b));
            weights[3 * t + 2] = angle(sub(a, c), sub(b, c));
        }
        // The triangles around each vertex, as corner numbers 3t + c.
        final int[] start = new int[vertexCount() + 1];
        for (final int v : triangles)
            start[v + 1]++;
        for (int v = 0; v < vertexCount(); v++)
            start[v + 1] += start[v];
        final int[] around = new int[triangles.length];
        final int[] filled = Arrays.copyOf(start, vertexCount());
        for (int i = 0; i < triangles.length; i++)
            around[filled[triangles[i]]++] = i;
        final double cosLimit = Math.cos(Math.toRadians(Math.min(180, creaseDegrees)));
        final float[] normals = new float[3 * triangles.length];
        final int[] corners = new int[triangles.length];
        for (int i = 0; i < triangles.length; i++) {
            final int t = i / 3, v = triangles[i];
            double x = 0, y = 0, z = 0;
            for (int j = start[v]; j < start[v + 1]; j++) {
                final int u = around[j] / 3;
                final double cos = faces[3 * t] * faces[3 * u] + faces[3 * t + 1] * faces[3 * u + 1]
                        + faces[3 * t + 2] * faces[3 * u + 2];
                if (cos >= cosLimit - 1e-12) {
                    x += weights[around[j]] * faces[3 * u];
                    y += weights[around[j]] * faces[3 * u + 1];
                    z += weights[around[j]] * faces[3 * u + 2];
                }
            }
            final double length = Math.sqrt(x * x + y * y + z * z);
            // A corner whose faces cancel out (a fold) has no normal; its triangle stays flat.
            corners[i] = length > 0 ? i : -1;
            normals[3 * i] = length > 0 ? (float) (x / length) : 0;
            normals[3 * i + 1] = length > 0 ? (float) (y / length) : 0;
            normals[3 * i + 2] = length > 0 ? (float) (z / length) : 0;
        }
        return with(vertices, normals, corners);
    }

    private double[] sub(final int p, final int q) {
        return new double[] { (double) vertices[3 * p] - vertices[3 * q], (double) vertices[3 * p + 1] - vertices[3 * q + 1],
                (double) vertices[3 * p + 2] - vertices[3 * q + 2] };
    }

    private static double[] cross(final double[] u, final double[] v) {
        return new double[] { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    }

    private static double dot(final double[] u, final double[] v) {
        return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    }

    private static double angle(final double[] u, final double[] v) {
        return Math.atan2(Math.sqrt(dot(cross(u, v), cross(u, v))), dot(u, v));
    }

    private static void addWeighted(final double[] sum, final int v, final double[] n, final double weight) {
        for (int k = 0; k < 3; k++)
            sum[3 * v + k] += weight * n[k];
    }
}
