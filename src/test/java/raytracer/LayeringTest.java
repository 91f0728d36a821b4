package raytracer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.spi.ToolProvider;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The seam between the course's API and the engine, as the compiled classes have it (read by
 * jdeps): the engine's packages know nothing of the course's, and the course's packages reach the
 * engine only through the adapter, {@code raytracer.compile}. The kernels (plain-number ray tests)
 * and {@code raytracer.math} (immutable values) are shared by both sides. The checks of
 * {@code check} see nothing but the course's packages.
 */
class LayeringTest {

    private static final Pattern EDGE = Pattern.compile("^\\s+(raytracer\\.\\S+)\\s+->\\s+(raytracer\\.\\S+)\\s");
    private static final List<String[]> edges = new ArrayList<>();

    @BeforeAll
    static void readDependencies() {
        final ToolProvider jdeps = ToolProvider.findFirst("jdeps")
                .orElseThrow(() -> new AssertionError("this JDK has no jdeps"));
        final StringWriter out = new StringWriter();
        final int code = jdeps.run(new PrintWriter(out), new PrintWriter(out), "-verbose:class", "-filter:none",
                Path.of("target", "classes").toString());
        assertEquals(0, code, out.toString());
        for (final String line : out.toString().split("\n")) {
            final Matcher m = EDGE.matcher(line);
            if (m.find())
                edges.add(new String[] { m.group(1), m.group(2) });
        }
        assertTrue(edges.size() > 100, "jdeps found only " + edges.size() + " dependencies:\n" + out);
    }

    private static String packageOf(final String className) {
        return className.substring(0, className.lastIndexOf('.'));
    }

    /** The dependencies from classes of the given packages to classes outside the allowed ones. */
    private static List<String> violations(final List<String> from, final List<String> allowed) {
        final List<String> bad = new ArrayList<>();
        for (final String[] e : edges)
            if (from.contains(packageOf(e[0])) && !allowed.contains(packageOf(e[1])))
                bad.add(e[0] + " -> " + e[1]);
        return bad;
    }

    @Test
    void enginePackages_dependOnlyOnEachOtherAndMath() {
        final List<String> engine = List.of("raytracer.engine", "raytracer.accel", "raytracer.kernel");
        final List<String> allowed = new ArrayList<>(engine);
        allowed.add("raytracer.math");

        assertEquals(List.of(), violations(engine, allowed));
    }

    @Test
    void coursePackages_reachTheEngineOnlyThroughTheAdapter() {
        final List<String> course = List.of("raytracer.core", "raytracer.core.def", "raytracer.geom",
                "raytracer.shade", "raytracer.math");
        final List<String> bad = new ArrayList<>();
        for (final String[] e : edges)
            if (course.contains(packageOf(e[0]))
                    && (packageOf(e[1]).equals("raytracer.engine") || packageOf(e[1]).equals("raytracer.accel")))
                bad.add(e[0] + " -> " + e[1]);

        assertEquals(List.of(), bad);
    }

    @Test
    void checks_useOnlyTheCourseApi() {
        // What check runs against an implementation must not lean on the project's engine, so that
        // the project's own report is earned through the same classes as anyone's.
        final List<String> allowed = List.of("raytracer.check.course", "raytracer.core", "raytracer.core.def",
                "raytracer.geom", "raytracer.shade", "raytracer.math", "raytracer.provenance", "raytracer.course");

        assertEquals(List.of(), violations(List.of("raytracer.check.course"), allowed));
    }

    @Test
    void courseMainScene_usesOnlyTheCoursesPackages() {
        // It is built on a student's framework copy too, which has nothing of the project's but the API.
        final List<String> course = List.of("raytracer.course", "raytracer.core", "raytracer.core.def",
                "raytracer.geom", "raytracer.shade", "raytracer.math");

        assertEquals(List.of(), violations(List.of("raytracer.course"), course));
    }
}
