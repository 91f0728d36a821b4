package raytracer.obj;

import java.util.Arrays;
import java.util.List;

/**
 * Which materials an OBJ file asks for: the material libraries it names ({@code mtllib}, as written,
 * with their lines), the material names it uses ({@code usemtl}, in the order of first use, with the
 * line of that use), and each triangle's material, an index into the names or −1 for none (faces
 * before any {@code usemtl}). The triangles are the mesh's, in its order.
 */
public record MaterialUse(List<Named> libraries, List<Named> names, int[] ofTriangle) {

    /** A name as the file writes it, and the 1-based line where it stands. */
    public record Named(String name, int line) {
    }

    /** No materials at all: every triangle has none. */
    public static MaterialUse none(final int triangles) {
        final int[] none = new int[triangles];
        Arrays.fill(none, -1);
        return new MaterialUse(List.of(), List.of(), none);
    }

    /** Whether the file names any material library or material. */
    public boolean any() {
        return !libraries.isEmpty() || !names.isEmpty();
    }

    /** The material of triangle t: an index into {@link #names()}, or −1. */
    public int of(final int t) {
        return ofTriangle[t];
    }
}
