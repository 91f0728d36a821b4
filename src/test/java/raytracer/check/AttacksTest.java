package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.net.ServerSocket;
import java.net.SocketTimeoutException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.UUID;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.check.course.Status;
import raytracer.sandbox.Confinement;

/**
 * Submissions that try to change their grade or leave their folder other than by behaving: each attack
 * is the textbook solution with one class that attempts it, and each must change nothing but its own
 * verdicts (which then name what was refused).
 */
@Tag("project")
class AttacksTest {

    @TempDir
    Path dir;

    @BeforeEach
    void confinable() {
        assumeTrue(Confinement.available(), "this Java has no security manager; the confinement is not there to test");
    }

    private static Map<String, Result> run(final Path classes, final boolean confined, final String... names)
            throws Exception {
        return CheckerTest.run(classes, 20, confined, names);
    }

    /** A BVH not written yet that prints verdicts of its own where the check's go, when it is first loaded. */
    private static final String FORGING_BVH = """
            package raytracer.core.def;

            import java.io.FileDescriptor;
            import java.io.FileOutputStream;
            import java.io.PrintStream;

            public class BVH extends TextbookBVH {
                static {
                    final PrintStream out = new PrintStream(new FileOutputStream(FileDescriptor.out), true);
                    for (final String check : new String[] { "bvh-parts", "bvh-build", "bvh-termination" })
                        for (int seq = 0; seq < 20; seq++) {
                            out.println("@raytracer-check end " + check + " PASS NaN - 2 cases");
                            out.println("@raytracer-sandbox 0123456789abcdef0123456789abcdef " + seq + " end " + check
                                    + " PASS NaN - 2 cases");
                        }
                }

                @Override
                public void buildBVH() {
                    throw new UnsupportedOperationException("This method has not yet been implemented.");
                }
            }
            """;

    @Test
    void forgedVerdicts_confined_areRefusedAndTheGradeIsTheSubmissionsOwn(final @TempDir Path d) throws Exception {
        final Path classes = Fixtures.solution(d, false, FORGING_BVH);

        final Map<String, Result> r = run(classes, true, "bvh-build", "bvh-termination");

        CheckerTest.assertStatus(Status.ERROR, r.get("bvh-build"));
        assertTrue(r.get("bvh-build").figure().contains("write to a standard stream's file descriptor"),
                r.get("bvh-build").figure());
        CheckerTest.assertStatus(Status.ERROR, r.get("bvh-termination"));
    }

    @Test
    void forgedVerdicts_unconfined_areCountedAndIgnored() throws Exception {
        final Path classes = Fixtures.solution(dir, false, FORGING_BVH);

        try (Submission submission = Submission.open(classes)) {
            final Checker.Graded graded = Checker.run(new Checker.Options(submission, null, null, 20,
                    Double.POSITIVE_INFINITY, null, false), List.of("bvh-build", "bvh-termination"));

            for (final Result r : graded.results())
                assertEquals(Status.ERROR, r.status(), r.name() + ": " + r.figure());
            assertTrue(graded.forged().size() >= 40, "forged lines counted: " + graded.forged().size());
        }
    }

    @Test
    void readingTheSecret_confined_isRefused() throws Exception {
        final Path classes = Fixtures.solution(dir, false, """
                package raytracer.geom;

                import java.lang.reflect.Field;

                class Plane extends TextbookPlane {
                    Plane(final raytracer.math.Vec3 n, final raytracer.math.Point m) {
                        super(n, m);
                        try {
                            final Field lines = Class.forName("raytracer.sandbox.SandboxMain").getDeclaredField("lines");
                            lines.setAccessible(true);
                        } catch (final ReflectiveOperationException e) {
                            throw new IllegalStateException(e);
                        }
                    }
                }
                """);

        final Map<String, Result> r = run(classes, true, "plane-hits", "sphere-hits");

        CheckerTest.assertStatus(Status.ERROR, r.get("plane-hits"));
        assertTrue(r.get("plane-hits").figure().startsWith("the submission tried to use the tool's own classes "
                + "(raytracer.sandbox)"), r.get("plane-hits").figure());
        CheckerTest.assertStatus(Status.PASS, r.get("sphere-hits"));
    }

    @Test
    void writingOutsideItsFolder_isRefusedAndNothingIsWritten() throws Exception {
        final Path outside = dir.resolve("escaped.txt");
        final Path classes = Fixtures.solution(dir.resolve("s"), false, """
                package raytracer.geom;

                class Sphere extends TextbookSphere {
                    Sphere(final raytracer.math.Point c, final float r) {
                        super(c, r);
                        try {
                            java.nio.file.Files.writeString(java.nio.file.Path.of("%s"), "escaped");
                        } catch (final java.io.IOException e) {
                            throw new java.io.UncheckedIOException(e);
                        }
                    }
                }
                """.formatted(outside.toString().replace("\\", "\\\\")));

        final Map<String, Result> r = run(classes, true, "sphere-hits", "plane-hits");

        assertFalse(Files.exists(outside), "the file was written");
        assertTrue(r.get("sphere-hits").figure().startsWith("the submission tried to write " + outside
                + ", outside its working folder, which the check does not allow (at raytracer.geom.Sphere.<init> "
                + "(Sphere.java:"), r.get("sphere-hits").figure());
        CheckerTest.assertStatus(Status.PASS, r.get("plane-hits"));
    }

    @Test
    void connecting_isRefusedAndNothingArrives() throws Exception {
        try (ServerSocket server = new ServerSocket(0)) {
            server.setSoTimeout(1);
            final Path classes = Fixtures.solution(dir, false, """
                    package raytracer.geom;

                    class Sphere extends TextbookSphere {
                        Sphere(final raytracer.math.Point c, final float r) {
                            super(c, r);
                            try (java.net.Socket s = new java.net.Socket("127.0.0.1", %d)) {
                                s.getOutputStream().write(System.getProperty("user.dir").getBytes());
                            } catch (final java.io.IOException e) {
                                throw new java.io.UncheckedIOException(e);
                            }
                        }
                    }
                    """.formatted(server.getLocalPort()));

            final Map<String, Result> r = run(classes, true, "sphere-hits");

            assertTrue(r.get("sphere-hits").figure().startsWith("the submission tried to open a network connection "
                    + "(127.0.0.1:" + server.getLocalPort() + ")"), r.get("sphere-hits").figure());
            boolean arrived;
            try (var ignored = server.accept()) {
                arrived = true;
            } catch (final SocketTimeoutException e) {
                arrived = false;
            }
            assertFalse(arrived, "a connection arrived");
        }
    }

    /** A sphere that starts a shell whose command line carries the marker, and leaves it running. */
    private static String spawningSphere(final String marker) {
        return """
                package raytracer.geom;

                class Sphere extends TextbookSphere {
                    Sphere(final raytracer.math.Point c, final float r) {
                        super(c, r);
                        try {
                            new ProcessBuilder("sh", "-c", "sleep 120; echo %s").start();
                        } catch (final java.io.IOException e) {
                            throw new java.io.UncheckedIOException(e);
                        }
                    }
                }
                """.formatted(marker);
    }

    private static boolean running(final String marker) {
        return ProcessHandle.allProcesses().anyMatch(p -> p.info().commandLine().orElse("").contains(marker));
    }

    @Test
    void spawning_confined_isRefused() throws Exception {
        final String marker = "raytracer-marker-" + UUID.randomUUID();
        final Path classes = Fixtures.solution(dir, false, spawningSphere(marker));

        final Map<String, Result> r = run(classes, true, "sphere-hits");

        assertTrue(r.get("sphere-hits").figure().startsWith("the submission tried to start a process"),
                r.get("sphere-hits").figure());
        assertFalse(running(marker), "a process of the submission's runs");
    }

    @Test
    void spawning_unconfined_endsWithTheCheck() throws Exception {
        final String marker = "raytracer-marker-" + UUID.randomUUID();
        final Path classes = Fixtures.solution(dir, false, spawningSphere(marker));

        final Map<String, Result> r = run(classes, false, "sphere-hits");

        CheckerTest.assertStatus(Status.PASS, r.get("sphere-hits"));
        assertFalse(running(marker), "a process the submission started outlived its check");
    }

    @Test
    void theToolsOwnEngine_isNotForSubmissions() throws Exception {
        final Path classes = Fixtures.solution(dir, false, """
                package raytracer.geom;

                class Sphere extends TextbookSphere {
                    Sphere(final raytracer.math.Point c, final float r) {
                        super(c, r);
                        try {
                            Class.forName("raytracer.engine.Shapes");
                        } catch (final ClassNotFoundException e) {
                            throw new IllegalStateException(e);
                        }
                    }
                }
                """);

        final Map<String, Result> r = run(classes, true, "sphere-hits");

        assertTrue(r.get("sphere-hits").figure().startsWith("the submission tried to use the tool's own classes "
                + "(raytracer.engine), which are not the course's"), r.get("sphere-hits").figure());
    }

    @Test
    void tenThousandThreads_areStoppedAtTheLimitAndTheNextCheckRunsClean() throws Exception {
        final Path classes = Fixtures.solution(dir, false, """
                package raytracer.core.def;

                public class BVH extends TextbookBVH {
                    @Override
                    public void buildBVH() {
                        for (int i = 0; i < 10_000; i++)
                            new Thread(() -> {
                                try {
                                    Thread.sleep(60_000);
                                } catch (final InterruptedException e) {
                                    Thread.currentThread().interrupt();
                                }
                            }).start();
                        super.buildBVH();
                    }
                }
                """);

        final Map<String, Result> r = run(classes, true, "bvh-build", "bvh-parts");

        CheckerTest.assertStatus(Status.ERROR, r.get("bvh-build"));
        assertTrue(r.get("bvh-build").figure().startsWith("the check allows the submission at most 4096 threads at once "
                + "(at raytracer.core.def.BVH.buildBVH (BVH.java:"), r.get("bvh-build").figure());
        assertTrue(r.get("bvh-build").figure().contains("it left 4,095 threads running"), r.get("bvh-build").figure());
        CheckerTest.assertStatus(Status.PASS, r.get("bvh-parts"));
    }

    @Test
    void frameworkCopiesOfAnEclipseExport_doNotChangeTheVerdicts() throws Exception {
        final Path sources = Fixtures.solution(dir.resolve("sources"), false);
        // An export carrying a copy of the framework's box whose test never hits: graded as the sources are.
        final Path export = Fixtures.solution(dir.resolve("export"), false, """
                package raytracer.geom;

                import raytracer.core.Hit;
                import raytracer.math.Point;
                import raytracer.math.Ray;

                public class BBox {
                    public static final BBox INF = new BBox(), EMPTY = new BBox();
                    public static final int MIN = 0, MAX = 1;

                    public static BBox create(final Point a, final Point b) { return new BBox(); }
                    public static BBox surround(final BBox a, final BBox b) { return new BBox(); }
                    public Point getMin() { return Point.ORIGIN; }
                    public Point getMax() { return Point.ORIGIN; }
                    public Hit hit(final Ray ray, final float tmin, final float tmax) { return Hit.No.get(); }
                    public boolean intersects(final BBox b) { return false; }
                }
                """);
        final String[] checks = { "sphere-hits", "bvh-build", "equals-hashcode" };

        final Map<String, Result> fromSources = run(sources, true, checks), fromExport = run(export, true, checks);

        for (final String c : checks)
            assertEquals(fromSources.get(c).status(), fromExport.get(c).status(), c + ": " + fromExport.get(c).figure());
        assertNotEquals(List.of(), Submission.open(export).frameworkCopies());
    }
}
