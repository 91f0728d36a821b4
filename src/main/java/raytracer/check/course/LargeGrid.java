package raytracer.check.course;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import raytracer.math.Point;

/**
 * The speed checks' model: a bumpy grid of 200,000 triangles. The reading check reads it as the
 * plainest OBJ there is (integer coordinates, one "f a b c" per triangle), so that every reader can
 * read it and only its speed shows; the building check makes the same triangles itself.
 */
public final class LargeGrid {

    public static final int TRIANGLES = 200_000;
    private static final int COLUMNS = 400, ROWS = TRIANGLES / 2 / COLUMNS;

    /** Takes the corners of a triangle. */
    @FunctionalInterface
    interface TriangleSink {
        void triangle(Point a, Point b, Point c);
    }

    private LargeGrid() {
    }

    /** The grid as an OBJ file. */
    public static void write(final Path file) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.US_ASCII)) {
            w.write("# " + TRIANGLES + " triangles for raytracer check\n");
            for (int j = 0; j <= ROWS; j++)
                for (int i = 0; i <= COLUMNS; i++)
                    w.write("v " + i + " " + height(i, j) + " " + j + "\n");
            for (int j = 0; j < ROWS; j++)
                for (int i = 0; i < COLUMNS; i++) {
                    final int a = j * (COLUMNS + 1) + i + 1, b = a + 1, c = a + COLUMNS + 1, d = c + 1;
                    w.write("f " + a + " " + b + " " + d + "\nf " + a + " " + d + " " + c + "\n");
                }
        }
    }

    /** The same triangles, in the file's order. */
    static void triangles(final TriangleSink sink) {
        for (int j = 0; j < ROWS; j++)
            for (int i = 0; i < COLUMNS; i++) {
                final Point a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i, j + 1), d = vertex(i + 1, j + 1);
                sink.triangle(a, b, d);
                sink.triangle(a, d, c);
            }
    }

    private static Point vertex(final int i, final int j) {
        return new Point(i, height(i, j), j);
    }

    private static int height(final int i, final int j) {
        return (i * 7 + j * 3) % 5;
    }
}
