package raytracer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.spi.ToolProvider;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The layers as the compiled classes have them (read by jdeps). The engine's packages know nothing
 * of the course's, and the course's packages reach the engine only through the adapters,
 * {@code raytracer.compile} and {@code raytracer.primitive}. The kernels (plain-number ray tests) and {@code raytracer.math}
 * (immutable values) are shared by both sides, the mesh and its file formats ({@code raytracer.mesh},
 * {@code raytracer.obj}) know neither. The checks of {@code check} see nothing but the
 * course's packages. No packages depend on each other in a circle, except the course's own
 * {@code core}, {@code core.def} and {@code geom}, whose API refers both ways; the course classes
 * that are facades over the project (its Renderer, OBJReader and Main) count as layers of their own,
 * above what they delegate to.
 */
@Tag("project")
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

    /** The course's classes whose work the project's packages do; each is a node of its own. */
    private static final Set<String> FACADES = Set.of("raytracer.core.Renderer", "raytracer.core.OBJReader",
            "raytracer.core.def.Main");
    /** The course's packages that refer to each other through its API. */
    private static final Set<String> COURSE_CYCLE = Set.of("raytracer.core", "raytracer.core.def", "raytracer.geom");

    /** A class's node in the package graph: its package, or itself for a facade (with its nested classes). */
    private static String node(final String className) {
        final String top = className.contains("$") ? className.substring(0, className.indexOf('$')) : className;
        return FACADES.contains(top) ? top : packageOf(top);
    }

    @Test
    void packages_dependOnEachOtherInNoCircle_butTheCoursesOwn() {
        final Map<String, Set<String>> graph = new TreeMap<>();
        for (final String[] e : edges) {
            final String a = node(e[0]), b = node(e[1]);
            graph.computeIfAbsent(a, k -> new TreeSet<>());
            graph.computeIfAbsent(b, k -> new TreeSet<>());
            if (!a.equals(b))
                graph.get(a).add(b);
        }
        final List<String> circles = new ArrayList<>();
        for (final Set<String> component : new StronglyConnected(graph).components())
            if (component.size() > 1 && !COURSE_CYCLE.containsAll(component)) {
                final StringBuilder why = new StringBuilder(component.toString());
                for (final String a : component)
                    for (final String b : graph.get(a))
                        if (component.contains(b))
                            why.append("\n  ").append(a).append(" -> ").append(b);
                circles.add(why.toString());
            }

        assertEquals(List.of(), circles);
    }

    /** Tarjan's strongly connected components. */
    private static final class StronglyConnected {
        private final Map<String, Set<String>> graph;
        private final Map<String, Integer> index = new HashMap<>(), low = new HashMap<>();
        private final Deque<String> stack = new ArrayDeque<>();
        private final Set<String> onStack = new HashSet<>();
        private final List<Set<String>> found = new ArrayList<>();

        StronglyConnected(final Map<String, Set<String>> graph) {
            this.graph = graph;
        }

        List<Set<String>> components() {
            for (final String v : graph.keySet())
                if (!index.containsKey(v))
                    visit(v);
            return found;
        }

        private void visit(final String v) {
            index.put(v, index.size());
            low.put(v, index.get(v));
            stack.push(v);
            onStack.add(v);
            for (final String w : graph.get(v)) {
                if (!index.containsKey(w)) {
                    visit(w);
                    low.put(v, Math.min(low.get(v), low.get(w)));
                } else if (onStack.contains(w)) {
                    low.put(v, Math.min(low.get(v), index.get(w)));
                }
            }
            if (low.get(v).equals(index.get(v))) {
                final Set<String> component = new TreeSet<>();
                String w;
                do {
                    w = stack.pop();
                    onStack.remove(w);
                    component.add(w);
                } while (!w.equals(v));
                found.add(component);
            }
        }
    }

    @Test
    void enginePackages_dependOnlyOnEachOtherAndMath() {
        final List<String> engine = List.of("raytracer.engine", "raytracer.accel", "raytracer.kernel");
        final List<String> allowed = new ArrayList<>(engine);
        allowed.add("raytracer.math");

        assertEquals(List.of(), violations(engine, allowed));
    }

    @Test
    void accelerationStructures_knowNothingOfTheProjectButThemselves() {
        // The tree and the bins take items as numbers with boxes; what an item is, the engine knows.
        assertEquals(List.of(), violations(List.of("raytracer.accel"), List.of("raytracer.accel")));
    }

    @Test
    void meshPackage_knowsNothingOfTheProjectButItself() {
        // A mesh is a value; what the course, the engine or a file format makes of it lives elsewhere.
        assertEquals(List.of(), violations(List.of("raytracer.mesh"), List.of("raytracer.mesh")));
    }

    @Test
    void sandboxPackage_knowsNothingOfTheProjectButItself() {
        // The sandbox loads the tool's classes afresh for each task: what it uses itself must not be among them.
        assertEquals(List.of(), violations(List.of("raytracer.sandbox"), List.of("raytracer.sandbox")));
    }

    @Test
    void objPackage_knowsNothingOfTheProjectButTheMesh() {
        // Reading and writing OBJ and MTL files changes with the formats, never with the course or the engine.
        assertEquals(List.of(), violations(List.of("raytracer.obj"), List.of("raytracer.obj", "raytracer.mesh")));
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
        // the project's own report is earned through the same classes as anyone's; of the sandbox it
        // runs in, it knows how a missing class and a refusal are told.
        final List<String> allowed = List.of("raytracer.check.course", "raytracer.core", "raytracer.core.def",
                "raytracer.geom", "raytracer.shade", "raytracer.math", "raytracer.provenance", "raytracer.course",
                "raytracer.sandbox");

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
