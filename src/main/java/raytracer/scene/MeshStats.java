package raytracer.scene;

import java.util.Locale;

/** What a mesh of a scene is made of: as its file has it (vertices, faces) and as it is rendered. */
public record MeshStats(String name, int vertices, int faces, int triangles, int skippedFaces) {

    public String describe() {
        return String.format(Locale.ROOT, "%s: %s, %s, %s%s", name, count(vertices, "vertex", "vertices"),
                count(faces, "face", "faces"), count(triangles, "triangle", "triangles"),
                skippedFaces == 0 ? "" : ", " + count(skippedFaces, "face", "faces") + " without area skipped");
    }

    /** n with the singular or the plural. */
    public static String count(final long n, final String one, final String many) {
        return n + " " + (n == 1 ? one : many);
    }
}
