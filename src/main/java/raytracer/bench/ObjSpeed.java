package raytracer.bench;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;

import raytracer.mesh.TriangleMesh;
import raytracer.obj.ObjParser;
import raytracer.obj.ObjWriter;
import raytracer.scene.Models;

/** How fast the OBJ parser reads the big mesh from a file, and how much it keeps. */
record ObjSpeed(int triangles, long fileBytes, double medianMs, long meshBytes) {

    static ObjSpeed measure(final Path dir, final boolean quick) throws IOException {
        final TriangleMesh ball = quick ? Models.bumpyBall(100, 100) : Models.bumpyBall(708, 708);
        final Path file = Files.createTempFile(dir, "bigmesh", ".obj");
        try {
            try (Writer w = Files.newBufferedWriter(file)) {
                ObjWriter.write(ball, "bench", w);
            }
            final double[] ms = new double[quick ? 2 : 5];
            for (int r = 0; r < ms.length; r++) {
                final long t0 = System.nanoTime();
                try (InputStream in = new BufferedInputStream(Files.newInputStream(file), 1 << 16)) {
                    ObjParser.read(in, file.toString(), 1, 0, 0, 0);
                }
                ms[r] = (System.nanoTime() - t0) / 1e6;
            }
            Arrays.sort(ms);
            return new ObjSpeed(ball.triangleCount(), Files.size(file), ms[ms.length / 2],
                    12L * ball.vertexCount() + 12L * ball.triangleCount());
        } finally {
            Files.deleteIfExists(file);
        }
    }

    String describe() {
        return String.format(Locale.ROOT,
                "The big mesh written as OBJ (%d triangles, %.1f MB) and read back by `ObjParser`: median read %.0f ms, "
                        + "%.2f M triangles/s. The mesh it keeps takes %.1f MB (12 bytes per vertex and per triangle); "
                        + "the file's bytes are held only while it is read.",
                triangles, fileBytes / 1e6, medianMs, triangles / (medianMs * 1e3), meshBytes / 1e6);
    }
}
