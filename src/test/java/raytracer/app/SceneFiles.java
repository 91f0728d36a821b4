package raytracer.app;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** Small scene files for the command-line tests. */
final class SceneFiles {

    /** A camera five units in front of the origin, looking at it. */
    static final String CAMERA = "camera: { position: [0, 0, -5], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 40 }\n";

    private SceneFiles() {
    }

    /** Writes the text as scene.yaml in dir. */
    static Path write(final Path dir, final String text) throws IOException {
        return Files.writeString(dir.resolve("scene.yaml"), text);
    }
}
