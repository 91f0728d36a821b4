package raytracer.check;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The speed checks' model: a bumpy grid of 200,000 triangles, in the plainest OBJ there is (integer
 * coordinates, one "f a b c" per triangle), so that every reader can read it and only its speed shows.
 */
final class LargeObj {

    static final int TRIANGLES = 200_000;
    private static final int COLUMNS = 400, ROWS = TRIANGLES / 2 / COLUMNS;

    private LargeObj() {
    }

    static void write(final Path file) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.US_ASCII)) {
            w.write("# " + TRIANGLES + " triangles for raytracer check\n");
            for (int j = 0; j <= ROWS; j++)
                for (int i = 0; i <= COLUMNS; i++)
                    w.write("v " + i + " " + (i * 7 + j * 3) % 5 + " " + j + "\n");
            for (int j = 0; j < ROWS; j++)
                for (int i = 0; i < COLUMNS; i++) {
                    final int a = j * (COLUMNS + 1) + i + 1, b = a + 1, c = a + COLUMNS + 1, d = c + 1;
                    w.write("f " + a + " " + b + " " + d + "\nf " + a + " " + d + " " + c + "\n");
                }
        }
    }
}
