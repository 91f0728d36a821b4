package raytracer.sandbox;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Whose the course's classes are: the impl classes a student writes, the framework classes the course
 * hands out (always the tool's, whatever a submission carries), by name. The framework's names come from
 * the course's signature list that ships in the jar.
 */
public final class CourseLayout {

    /** The classes of the course's impl folder, a submission's own work, in the course's order. */
    public static final List<String> IMPL = List.of("raytracer.geom.GeomFactory", "raytracer.geom.Plane",
            "raytracer.geom.Sphere", "raytracer.shade.ShaderFactory", "raytracer.shade.CheckerBoard",
            "raytracer.shade.Phong", "raytracer.core.OBJReader", "raytracer.core.def.BVH");

    /**
     * The impl classes whose names the course fixes, the files it hands out to be edited; the shapes and
     * shaders they make (Plane, Sphere, CheckerBoard, Phong) a solution may name as it likes.
     */
    public static final List<String> REQUIRED = List.of("raytracer.geom.GeomFactory", "raytracer.shade.ShaderFactory",
            "raytracer.core.OBJReader", "raytracer.core.def.BVH");

    /** The packages of the course's API, the only ones of the tool a submission may use. */
    public static final List<String> PACKAGES = List.of("raytracer.math", "raytracer.geom", "raytracer.core",
            "raytracer.core.def", "raytracer.shade");

    /** The course's signature list, in javap's format. */
    public static final String SIGNATURES = "/raytracer/check/api-signatures.txt";

    private static final Set<String> FRAMEWORK = framework();

    private CourseLayout() {
    }

    /** Whether the class (a nested one too) is one of the impl classes. */
    public static boolean isImpl(final String className) {
        return IMPL.contains(topLevel(className));
    }

    /** Whether the class (a nested one too) is one the course's framework hands out written. */
    public static boolean isFramework(final String className) {
        return FRAMEWORK.contains(topLevel(className));
    }

    /** "Phong" for raytracer.shade.Phong and for raytracer.shade.Phong$1. */
    public static String simpleName(final String className) {
        final String top = topLevel(className);
        return top.substring(top.lastIndexOf('.') + 1);
    }

    /** The top-level class a binary name belongs to: raytracer.core.Hit for raytracer.core.Hit$No. */
    public static String topLevel(final String className) {
        final int dollar = className.indexOf('$');
        return dollar < 0 ? className : className.substring(0, dollar);
    }

    /** The package of a binary class name, "" for the unnamed package. */
    public static String packageOf(final String className) {
        final int dot = className.lastIndexOf('.');
        return dot < 0 ? "" : className.substring(0, dot);
    }

    private static Set<String> framework() {
        final Pattern declaration = Pattern.compile("\\b(?:class|interface|enum|record) ([\\w.$]+)");
        final Set<String> names = new TreeSet<>();
        try (InputStream in = CourseLayout.class.getResourceAsStream(SIGNATURES)) {
            if (in == null)
                throw new IllegalStateException("the jar lacks " + SIGNATURES);
            final BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                final Matcher m = declaration.matcher(line);
                if (!line.startsWith(" ") && m.find() && !isImpl(m.group(1)))
                    names.add(topLevel(m.group(1)));
            }
        } catch (final IOException e) {
            throw new UncheckedIOException(e);
        }
        return Set.copyOf(names);
    }
}
