package raytracer.obj;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.Writer;
import java.math.BigDecimal;

import raytracer.mesh.TriangleMesh;

/**
 * Writes a mesh as OBJ text: a header comment, then v and f lines (1-based). Numbers are plain
 * decimals (never an exponent), each the shortest that reads back as the same float, so that any
 * reader that reads the course's bunny (a student's, say) reads them.
 */
public final class ObjWriter {

    private ObjWriter() {
    }

    public static void write(final TriangleMesh mesh, final String header, final Writer out) throws IOException {
        final BufferedWriter w = new BufferedWriter(out);
        for (final String line : header.split("\n"))
            w.write("# " + line + "\n");
        for (int v = 0; v < mesh.vertexCount(); v++)
            w.write("v " + plain(mesh.coordinate(v, 0)) + " " + plain(mesh.coordinate(v, 1)) + " "
                    + plain(mesh.coordinate(v, 2)) + "\n");
        final float[] normals = mesh.normalArray();
        for (int n = 0; n < normals.length; n += 3)
            w.write("vn " + plain(normals[n]) + " " + plain(normals[n + 1]) + " " + plain(normals[n + 2]) + "\n");
        for (int t = 0; t < mesh.triangleCount(); t++) {
            w.write("f");
            for (int c = 0; c < 3; c++) {
                w.write(" " + (mesh.corner(t, c) + 1));
                if (mesh.cornerNormal(t, c) >= 0)
                    w.write("//" + (mesh.cornerNormal(t, c) + 1));
            }
            w.write("\n");
        }
        w.flush();
    }

    /** Float.toString's digits (the shortest that round-trip) without its exponent; zeros keep their sign. */
    static String plain(final float f) {
        return f == 0 ? Float.toString(f) : new BigDecimal(Float.toString(f)).toPlainString();
    }
}
