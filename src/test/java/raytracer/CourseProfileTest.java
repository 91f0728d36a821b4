package raytracer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/**
 * The pom's course profile ({@code mvn -Pcourse test}) leaves out every package of the project's
 * tests but {@code raytracer.course}, so that a new package of tests cannot slip into a student's
 * report of their own code.
 */
class CourseProfileTest {

    private static final Pattern EXCLUDE = Pattern.compile("<exclude>raytracer/([a-z]+)/\\*\\*</exclude>");

    @Test
    void courseProfile_excludesEveryTestPackageButTheCourses() throws IOException {
        final String pom = Files.readString(Path.of("pom.xml"));
        final String profile = pom.substring(pom.indexOf("<id>course</id>"), pom.indexOf("</profile>", pom.indexOf("<id>course</id>")));
        final List<String> excluded = new ArrayList<>();
        final Matcher m = EXCLUDE.matcher(profile);
        while (m.find())
            excluded.add(m.group(1));
        final List<String> packages;
        try (Stream<Path> dirs = Files.list(Path.of("src", "test", "java", "raytracer"))) {
            packages = dirs.filter(Files::isDirectory).map(p -> p.getFileName().toString())
                    .filter(n -> !n.equals("course")).sorted().toList();
        }

        assertEquals(packages, excluded.stream().sorted().toList());
        assertTrue(profile.contains("<exclude>raytracer/*</exclude>"), "the top-level tests are not excluded");
    }
}
