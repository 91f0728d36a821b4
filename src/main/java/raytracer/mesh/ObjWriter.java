package raytracer.mesh;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.Writer;

/** Writes a mesh as OBJ text: a header comment, then v and f lines (1-based). */
public final class ObjWriter {

    private ObjWriter() {
    }

    public static void write(final TriangleMesh mesh, final String header, final Writer out) throws IOException {
        final BufferedWriter w = new BufferedWriter(out);
        for (final String line : header.split("\n"))
            w.write("# " + line + "\n");
        for (int v = 0; v < mesh.vertexCount(); v++)
            w.write("v " + mesh.coordinate(v, 0) + " " + mesh.coordinate(v, 1) + " " + mesh.coordinate(v, 2) + "\n");
        final float[] normals = mesh.normalArray();
        for (int n = 0; n < normals.length; n += 3)
            w.write("vn " + normals[n] + " " + normals[n + 1] + " " + normals[n + 2] + "\n");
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
}
