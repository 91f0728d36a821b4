package raytracer.scene;

import java.util.Locale;

import raytracer.mesh.ObjParser;

/**
 * What a mesh of a scene is made of: as its file has it (vertices, faces) and as it is rendered, and
 * which of its file's statements were ignored ({@code ObjParser.Result.describeIgnored}, "" for none).
 */
public record MeshStats(String name, int vertices, int faces, int triangles, int skippedFaces, String ignored) {

    public MeshStats(final String name, final int vertices, final int faces, final int triangles, final int skippedFaces) {
        this(name, vertices, faces, triangles, skippedFaces, "");
    }

    /** The mesh read from a file: its counts and what it ignored. */
    public static MeshStats of(final String name, final ObjParser.Result read) {
        return new MeshStats(name, read.mesh().vertexCount(), read.faces(), read.mesh().triangleCount(),
                read.degenerateFaces(), read.describeIgnored());
    }

    /** A mesh read by a reader that does not count (a student's OBJReader): every count −1. */
    public static MeshStats unknown(final String name) {
        return new MeshStats(name, -1, -1, -1, 0, "");
    }

    /** "ignored 2 usemtl, 120 vt in model.obj: materials, texture coordinates ... are not rendered", or null. */
    public String ignoredWarning() {
        return ignored.isEmpty() ? null : name + ": ignored " + ignored + " (materials, texture coordinates, lines and "
                + "points are not rendered)";
    }

    public String describe() {
        if (triangles < 0)
            return name + ": read by the class path's OBJReader, not counted";
        return String.format(Locale.ROOT, "%s: %s, %s, %s%s", name, count(vertices, "vertex", "vertices"),
                count(faces, "face", "faces"), count(triangles, "triangle", "triangles"),
                skippedFaces == 0 ? "" : ", " + count(skippedFaces, "face", "faces") + " without area skipped");
    }

    /** n with the singular or the plural. */
    public static String count(final long n, final String one, final String many) {
        return n + " " + (n == 1 ? one : many);
    }
}
