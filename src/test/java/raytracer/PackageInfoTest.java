package raytracer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.TreeSet;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** Every package says what it holds, in a package-info of the main source root. */
@Tag("project")
class PackageInfoTest {

    @Test
    void everyPackage_hasAPackageInfo() throws IOException {
        final TreeSet<Path> packages = new TreeSet<>();
        for (final Path root : List.of(Path.of("src", "main", "java"), Path.of("src", "impl", "java")))
            try (Stream<Path> files = Files.walk(root)) {
                files.filter(f -> f.toString().endsWith(".java")).forEach(f -> packages.add(root.relativize(f.getParent())));
            }
        final List<Path> without = packages.stream()
                .filter(p -> !Files.isRegularFile(Path.of("src", "main", "java").resolve(p).resolve("package-info.java")))
                .toList();

        assertEquals(List.of(), without);
    }
}
