package raytracer.sandbox;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.reflect.InvocationTargetException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.Permissions;
import java.util.Map;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.check.Fixtures;

/** What a task's loader gives the submission's code, and what it keeps from it (no security manager needed). */
@Tag("project")
class SandboxLoaderTest {

    @TempDir
    Path dir;

    private SandboxLoader loader(final Path classes, final Map<String, String> notCompiled) throws Exception {
        return new SandboxLoader(getClass().getClassLoader(), ClassSource.open(classes), new Permissions(), notCompiled);
    }

    /** The textbook solution compiled, without the named impl classes (and their nested ones). */
    private Path solutionWithout(final String... simpleNames) throws Exception {
        final Path classes = Fixtures.solution(dir, false);
        try (var files = Files.walk(classes)) {
            for (final Path f : files.filter(Files::isRegularFile).toList())
                for (final String n : simpleNames)
                    if (f.getFileName().toString().equals(n + ".class") || f.getFileName().toString().startsWith(n + "$"))
                        Files.delete(f);
        }
        return classes;
    }

    @Test
    void loadClass_implClassTheSubmissionLacks_isMissingNotTheTools() throws Exception {
        final SandboxLoader l = loader(solutionWithout("Phong"), Map.of());

        final MissingClassException e = assertThrows(MissingClassException.class,
                () -> l.loadClass("raytracer.shade.Phong"));

        assertEquals("Phong is missing from the submission", e.getMessage());
    }

    @Test
    void loadClass_implClassThatDidNotCompile_saysWhy() throws Exception {
        final SandboxLoader l = loader(solutionWithout("Phong"),
                Map.of("raytracer.shade.Phong", "Phong did not compile: Phong.java:3:1: reached end of file"));

        final MissingClassException e = assertThrows(MissingClassException.class,
                () -> l.loadClass("raytracer.shade.Phong"));

        assertEquals("Phong did not compile: Phong.java:3:1: reached end of file", e.getMessage());
    }

    @Test
    void loadClass_theSubmissionsImplClass_isDefinedFromTheSubmission() throws Exception {
        final Path classes = solutionWithout();
        final SandboxLoader l = loader(classes, Map.of());

        final Class<?> plane = l.loadClass("raytracer.geom.Plane");

        assertTrue(l.isSubmitted(plane));
        assertEquals(classes.toUri().toURL(), plane.getProtectionDomain().getCodeSource().getLocation());
    }

    @Test
    void loadClass_frameworkClassTheSubmissionCarries_isTheTools() throws Exception {
        final Path classes = solutionWithout();
        // A copy of the framework's Vec3 in the submission, as an Eclipse bin/ has one.
        Files.createDirectories(classes.resolve("raytracer/math"));
        Files.copy(Path.of("target/classes/raytracer/math/Vec3.class"), classes.resolve("raytracer/math/Vec3.class"));
        final SandboxLoader l = loader(classes, Map.of());

        final Class<?> vec3 = l.loadClass("raytracer.math.Vec3");

        assertTrue(!l.isSubmitted(vec3));
        assertNotEquals(classes.toUri().toURL(), vec3.getProtectionDomain().getCodeSource().getLocation());
    }

    @Test
    void loadClass_twoLoaders_holdTwoCopiesOfEveryClass() throws Exception {
        final Path classes = solutionWithout();

        assertNotSame(loader(classes, Map.of()).loadClass("raytracer.core.OBJReader"),
                loader(classes, Map.of()).loadClass("raytracer.core.OBJReader"));
        assertNotSame(loader(classes, Map.of()).loadClass("raytracer.core.def.SimpleAccelerator"),
                loader(classes, Map.of()).loadClass("raytracer.core.def.SimpleAccelerator"));
    }

    @Test
    void loadClass_toolClassAskedForBySubmissionCode_isNotGiven() throws Exception {
        final Path classes = Fixtures.solution(dir, false, """
                package raytracer.geom;

                public final class Probe {
                    public static Object engine() throws Exception {
                        return Probe.class.getClassLoader().loadClass("raytracer.engine.Shapes");
                    }
                }
                """);
        final SandboxLoader l = loader(classes, Map.of());

        final InvocationTargetException e = assertThrows(InvocationTargetException.class,
                () -> l.loadClass("raytracer.geom.Probe").getMethod("engine").invoke(null));

        assertTrue(e.getCause() instanceof ClassNotFoundException, e.getCause().toString());
        assertTrue(e.getCause().getMessage().contains("not for submissions"), e.getCause().getMessage());
    }

    @Test
    void getResource_serviceFileOfTheSubmission_isNotFound() throws Exception {
        final Path classes = solutionWithout();
        Files.createDirectories(classes.resolve("META-INF/services"));
        Files.writeString(classes.resolve("META-INF/services/javax.imageio.spi.ImageWriterSpi"), "raytracer.geom.Plane\n");
        Files.writeString(classes.resolve("notes.txt"), "mine");

        final SandboxLoader l = loader(classes, Map.of());

        assertNull(l.getResource("META-INF/services/javax.imageio.spi.ImageWriterSpi"));
        assertTrue(l.getResource("notes.txt") != null);
    }
}
