package raytracer.scene;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import raytracer.obj.ObjParser;

/**
 * What a mesh of a scene is made of: as its file has it (vertices, faces) and as it is rendered,
 * which of its file's statements were ignored ({@code ObjParser.Result.describeIgnored}, "" for
 * none), and what its materials are and lack ({@link ModelMaterials}).
 */
public record MeshStats(String name, int vertices, int faces, int triangles, int skippedFaces, String ignored,
        ModelMaterials materials) {

    public MeshStats(final String name, final int vertices, final int faces, final int triangles, final int skippedFaces) {
        this(name, vertices, faces, triangles, skippedFaces, "", null);
    }

    /** The mesh read from a file: its counts, what it ignored, and its materials (null: none of its own). */
    public static MeshStats of(final String name, final ObjParser.Result read, final ModelMaterials materials) {
        return new MeshStats(name, read.mesh().vertexCount(), read.faces(), read.mesh().triangleCount(),
                read.degenerateFaces(), read.describeIgnored(), materials);
    }

    /** A mesh read by a reader that does not count (a student's OBJReader): every count −1. */
    public static MeshStats unknown(final String name) {
        return new MeshStats(name, -1, -1, -1, 0, "", null);
    }

    /**
     * What the user should know about the mesh, each naming it (or the file it concerns): statements
     * left out, faces skipped, materials missing.
     */
    public List<String> warnings() {
        final List<String> w = new ArrayList<>();
        if (!ignored.isEmpty())
            w.add(name + ": ignored " + ignored + " (lines, points and other statements are not rendered)");
        if (skippedFaces > 0)
            w.add(name + ": skipped " + count(skippedFaces, "face", "faces") + " that " + (skippedFaces == 1 ? "has" : "have")
                    + " no area");
        if (materials != null)
            w.addAll(materials.warnings());
        return w;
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
