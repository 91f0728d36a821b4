package raytracer.check;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The files the project ships for the fidelity check: the model in the bunny's place and the picture
 * the project renders of the course scene with it. They are in the jar; a build without them (an
 * IDE's class folder) finds them in the project directory instead.
 */
final class Bundled {

    static final String MODEL = "scenes/pebble.obj", PICTURE = "reference/course-pebble-640x480.png";

    private Bundled() {
    }

    /** The file as a path: copied out of the class path into work, else in the working directory; null if neither has it. */
    static Path find(final String path, final Path work) throws IOException {
        try (InputStream in = Bundled.class.getResourceAsStream("/" + path)) {
            if (in != null) {
                final Path copy = work.resolve(Path.of(path).getFileName());
                Files.copy(in, copy);
                return copy;
            }
        }
        final Path local = Path.of(path);
        return Files.isRegularFile(local) ? local : null;
    }
}
