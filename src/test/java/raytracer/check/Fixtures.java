package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;

import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;

/**
 * Small broken implementations of course classes, compiled in the test against the project's
 * classes, for {@code check --impl} to grade.
 */
public final class Fixtures {

    /** The textbook sphere test in float: the quadratic as it stands, no care for cancellation. */
    public static final String FLOAT_SPHERE = """
            package raytracer.geom;

            import raytracer.core.Hit;
            import raytracer.core.Obj;
            import raytracer.math.Point;
            import raytracer.math.Ray;
            import raytracer.math.Vec2;
            import raytracer.math.Vec3;

            class Sphere extends BBoxedPrimitive {
                private final Point c;
                private final float r;

                Sphere(final Point c, final float r) {
                    super(BBox.create(c.sub(new Vec3(r, r, r)), c.add(new Vec3(r, r, r))));
                    this.c = c;
                    this.r = r;
                }

                @Override
                public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
                    final Vec3 oc = ray.base().sub(c);
                    final float a = ray.dir().dot(ray.dir()), b = 2 * oc.dot(ray.dir()), k = oc.dot(oc) - r * r;
                    final float disc = b * b - 4 * a * k;
                    if (disc < 0)
                        return Hit.No.get();
                    final float t = (-b - (float) Math.sqrt(disc)) / (2 * a);
                    if (t < tmin || t > tmax)
                        return Hit.No.get();
                    final Point p = ray.eval(t);
                    final Vec3 n = p.sub(c).normalized();
                    return new Hit() {
                        public boolean hits() { return true; }
                        public float getParameter() { return t; }
                        public Point getPoint() { return p; }
                        public Vec3 getNormal() { return n; }
                        public Vec2 getUV() { return Util.computeSphereUV(n); }
                        public Obj get() { return obj; }
                    };
                }

                @Override
                public boolean equals(final Object o) {
                    return o instanceof Sphere && ((Sphere) o).c.equals(c) && ((Sphere) o).r == r;
                }

                @Override
                public int hashCode() {
                    return c.hashCode() * 31 + Float.floatToIntBits(r);
                }
            }
            """;

    /** A factory whose sphere takes a double radius and that has no triangles. */
    public static final String OTHER_FACTORY = """
            package raytracer.geom;

            import raytracer.math.Point;
            import raytracer.math.Vec3;

            public final class GeomFactory {
                private GeomFactory() {
                }

                public static Primitive createPlane(final Point a, final Point b, final Point c) {
                    return null;
                }

                public static Primitive createPlane(final Vec3 n, final Point supp) {
                    return null;
                }

                public static Primitive createSphere(final Point m, final double r) {
                    return null;
                }
            }
            """;

    /** A BVH whose buildBVH never returns. */
    public static final String HANGING_BVH = """
            package raytracer.core.def;

            public class BVH extends TextbookBVH {
                @Override
                public void buildBVH() {
                    while (true)
                        Thread.onSpinWait();
                }
            }
            """;

    /** A plane whose hit test ends the JVM. */
    public static final String EXITING_PLANE = """
            package raytracer.geom;

            import raytracer.core.Hit;
            import raytracer.core.Obj;
            import raytracer.math.Point;
            import raytracer.math.Ray;
            import raytracer.math.Vec3;

            class Plane extends TextbookPlane {
                Plane(final Vec3 n, final Point supp) {
                    super(n, supp);
                }

                @Override
                public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
                    System.exit(3);
                    return Hit.No.get();
                }
            }
            """;

    /** A sphere whose hit test keeps everything it allocates. */
    public static final String HOARDING_SPHERE = """
            package raytracer.geom;

            import java.util.ArrayList;
            import java.util.List;
            import raytracer.core.Hit;
            import raytracer.core.Obj;
            import raytracer.math.Point;
            import raytracer.math.Ray;

            class Sphere extends TextbookSphere {
                Sphere(final Point c, final float r) {
                    super(c, r);
                }

                @Override
                public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
                    final List<long[]> kept = new ArrayList<>();
                    while (true)
                        kept.add(new long[1 << 20]);
                }
            }
            """;

    /** A Phong shader that recurses until the stack overflows. */
    public static final String RECURSING_PHONG = """
            package raytracer.shade;

            import raytracer.core.Hit;
            import raytracer.core.Shader;
            import raytracer.core.Trace;
            import raytracer.math.Color;

            class Phong extends TextbookPhong {
                Phong(final Shader inner, final Color ambient, final float kd, final float ks, final float shininess) {
                    super(inner, ambient, kd, ks, shininess);
                }

                @Override
                public Color shade(final Hit hit, final Trace trace) {
                    return shade(hit, trace).add(Color.BLACK);
                }
            }
            """;

    /** A BVH whose search is not written yet: it throws, as the course's skeleton does. */
    public static final String THROWING_BVH_HIT = """
            package raytracer.core.def;

            import raytracer.core.Hit;
            import raytracer.core.Obj;
            import raytracer.math.Ray;

            public class BVH extends TextbookBVH {
                @Override
                public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
                    throw new UnsupportedOperationException("This method has not yet been implemented.");
                }
            }
            """;

    /** A Plane that reports its hit at any distance, ignoring [tmin, tmax], as many solutions do. */
    public static final String PLANE_IGNORING_RANGE = """
            package raytracer.geom;

            import raytracer.core.Hit;
            import raytracer.core.Obj;
            import raytracer.math.Point;
            import raytracer.math.Ray;
            import raytracer.math.Vec3;

            class Plane extends TextbookPlane {
                Plane(final Vec3 n, final Point m) {
                    super(n, m);
                }

                @Override
                public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
                    return super.hitTest(ray, obj, Float.NEGATIVE_INFINITY, Float.POSITIVE_INFINITY);
                }
            }
            """;

    private Fixtures() {
    }

    /**
     * The textbook course solution of src/test/resources/solutions (its 2023–2024 BVH, or with
     * edition2015 the 2015–2021 one) compiled into dir/classes against the project's classes, with the
     * classes of the given sources in place of its own of the same name (or beside them, for other
     * names); a replaced class stays compiled as Textbook&lt;Name&gt;, for the sources to extend.
     */
    public static Path solution(final Path dir, final boolean edition2015, final String... sources) throws IOException {
        final List<Path> written = solutionSources(dir.resolve("src"), edition2015, sources);
        final List<String> args = new ArrayList<>(List.of("-d", dir.resolve("classes").toString(), "-cp",
                System.getProperty("java.class.path"), "-proc:none", "-nowarn"));
        written.forEach(f -> args.add(f.toString()));
        final JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        final ByteArrayOutputStream errors = new ByteArrayOutputStream();
        assertEquals(0, javac.run(null, errors, errors, args.toArray(new String[0])),
                errors.toString(StandardCharsets.UTF_8));
        return dir.resolve("classes");
    }

    /** The sources of {@link #solution}, written under root (root/raytracer/...), not compiled; returns the files. */
    public static List<Path> solutionSources(final Path root, final boolean edition2015, final String... sources)
            throws IOException {
        final Map<String, String> files = new TreeMap<>();
        read(files, "/solutions/textbook");
        if (edition2015)
            read(files, "/solutions/textbook-2015");
        for (final String source : sources) {
            final String pkg = source.substring(source.indexOf("package ") + 8, source.indexOf(';'));
            final int at = source.indexOf("class ") + 6;
            final String name = pkg.replace('.', '/') + "/" + source.substring(at, source.indexOf(' ', at)) + ".java";
            final String replaced = files.get(name);
            final String simple = name.substring(name.lastIndexOf('/') + 1, name.length() - 5);
            // The textbook class renamed, so that the replacement may extend it; a class of another name is added.
            if (replaced != null)
                files.put(name.replace(simple + ".java", "Textbook" + simple + ".java"),
                        replaced.replaceAll("\\b" + simple + "\\b", "Textbook" + simple));
            files.put(name, source);
        }
        final List<Path> written = new ArrayList<>();
        for (final Map.Entry<String, String> f : files.entrySet()) {
            final Path file = root.resolve(f.getKey());
            Files.createDirectories(file.getParent());
            Files.writeString(file, f.getValue());
            written.add(file);
        }
        return written;
    }

    /** The .java files under the class path resource folder, by their path in it. */
    private static void read(final Map<String, String> files, final String folder) throws IOException {
        final Path root;
        try {
            root = Path.of(Fixtures.class.getResource(folder).toURI());
        } catch (final URISyntaxException e) {
            throw new IOException(e);
        }
        try (Stream<Path> walk = Files.walk(root)) {
            for (final Path p : walk.filter(f -> f.toString().endsWith(".java")).toList())
                files.put(root.relativize(p).toString().replace('\\', '/'), Files.readString(p));
        }
    }

    /**
     * A textbook class (its path under solutions/textbook, as "raytracer/shade/Phong.java") with text
     * replaced: pairs of what to find, which must be there, and what to put instead. A defect made by
     * hand, with the rest of the class as the textbook has it.
     */
    public static String mutant(final String path, final String... findAndReplace) throws IOException {
        final Map<String, String> files = new TreeMap<>();
        read(files, "/solutions/textbook");
        String source = files.get(path);
        if (source == null)
            throw new IllegalArgumentException("no textbook class " + path);
        for (int i = 0; i < findAndReplace.length; i += 2) {
            if (!source.contains(findAndReplace[i]))
                throw new IllegalArgumentException(path + " has no \"" + findAndReplace[i] + "\"");
            source = source.replace(findAndReplace[i], findAndReplace[i + 1]);
        }
        return source;
    }
}
