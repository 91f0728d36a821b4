package raytracer.check.course;

import java.nio.file.Path;

/**
 * What the checks are given by the command: the model of the course scene, a directory for files
 * they write (rendered pictures), the large OBJ the speed checks read, and the picture's size.
 */
public record Setup(Path model, Path work, Path largeObj, int width, int height) {
}
