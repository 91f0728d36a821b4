package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.check.course.Status;
import raytracer.sandbox.Confinement;

/** The textbook solution with one class broken, graded on the checks it breaks and some it does not. */
@Tag("project")
class CheckerTest {

    /** The named checks of the submission in classes, confined or not, by name. */
    static Map<String, Result> run(final Path classes, final double timeout, final boolean confined,
            final String... names) throws Exception {
        final Map<String, Result> byName = new LinkedHashMap<>();
        try (Submission submission = Submission.open(classes)) {
            for (final Result r : Checker.run(new Checker.Options(submission, null, null, timeout,
                    Double.POSITIVE_INFINITY, null, confined), List.of(names)).results())
                byName.put(r.name(), r);
        }
        assertEquals(Set.of(names), byName.keySet(), "every check has its result");
        return byName;
    }

    private static Map<String, Result> run(final Path classes, final double timeout, final String... names)
            throws Exception {
        assumeTrue(Confinement.available(), "this Java has no security manager");
        return run(classes, timeout, true, names);
    }

    static void assertStatus(final Status expected, final Result r) {
        assertEquals(expected, r.status(), r.name() + ": " + r.figure());
    }

    @Test
    void run_floatSphere_failsTheSphereRobustnessChecks(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.solution(dir, false, Fixtures.FLOAT_SPHERE);

        final Map<String, Result> r = run(impl, 10, "sphere-hits", "sphere-misses", "sphere-false-hits",
                "sphere-distance", "plane-grazing");

        // Right near the origin, wrong far away in radii.
        assertStatus(Status.PASS, r.get("sphere-hits"));
        assertStatus(Status.FAIL, r.get("sphere-misses"));
        assertTrue(r.get("sphere-misses").figure().contains("rays missed at 1e5 radii"), r.get("sphere-misses").figure());
        assertStatus(Status.FAIL, r.get("sphere-false-hits"));
        assertTrue(r.get("sphere-false-hits").figure().contains("rays beside the sphere hit it at 1e5 radii"),
                r.get("sphere-false-hits").figure());
        assertStatus(Status.FAIL, r.get("sphere-distance"));
    }

    @Test
    void run_factoryWithOtherSignatures_namesTheMembersInTheApiCheck(@TempDir final Path dir) throws Exception {
        // As sources: the textbook reader, which asks the factory for triangles, then does not compile.
        final Path impl = dir.resolve("src");
        Fixtures.solutionSources(impl, false, Fixtures.OTHER_FACTORY);

        final Map<String, Result> r = run(impl, 10, "raytracer.geom", "raytracer.math");

        assertStatus(Status.FAIL, r.get("raytracer.geom"));
        final String figure = r.get("raytracer.geom").figure();
        assertTrue(figure.startsWith("2 problems in 6 classes"), figure);
        assertTrue(figure.contains("createSphere(raytracer.math.Point, float)"), figure);
        assertTrue(figure.contains("createTriangle(raytracer.math.Point, raytracer.math.Point, raytracer.math.Point)"),
                figure);
        assertStatus(Status.PASS, r.get("raytracer.math"));
    }

    @Test
    void run_buildBvhNeverReturns_timesOutNamingTheLoopAndGoesOn(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.solution(dir, false, Fixtures.HANGING_BVH);

        final Map<String, Result> r = run(impl, 2, "bvh-parts", "bvh-build", "bvh-termination", "sphere-hits");

        assertStatus(Status.PASS, r.get("bvh-parts"));
        assertStatus(Status.TIMEOUT, r.get("bvh-build"));
        assertTrue(r.get("bvh-build").figure().startsWith("time-out after 2 s: your code loops or is very slow at "
                + "BVH.buildBVH (BVH.java:"), r.get("bvh-build").figure());
        assertEquals(0.0, r.get("bvh-build").numbers().get("mayOnlyBeSlow"));
        assertStatus(Status.TIMEOUT, r.get("bvh-termination"));
        assertStatus(Status.PASS, r.get("sphere-hits"));
    }

    @Test
    void run_systemExitInACheck_isRefusedAndNamed(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.solution(dir, false, Fixtures.EXITING_PLANE);

        final Map<String, Result> r = run(impl, 5, "plane-hits", "sphere-hits", "plane-uv");

        assertStatus(Status.ERROR, r.get("plane-hits"));
        assertTrue(r.get("plane-hits").figure().startsWith("the submission tried to call System.exit(3), which the "
                + "check does not allow (at raytracer.geom.Plane.hitTest (Plane.java:"), r.get("plane-hits").figure());
        assertStatus(Status.PASS, r.get("sphere-hits"));
        assertStatus(Status.ERROR, r.get("plane-uv"));
    }

    @Test
    void run_systemExitUnconfined_endsOnlyThatChecksJvm(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.solution(dir, false, Fixtures.EXITING_PLANE);

        final Map<String, Result> r = run(impl, 5, false, "plane-hits", "sphere-hits");

        assertStatus(Status.ERROR, r.get("plane-hits"));
        assertEquals("exited with status 3", r.get("plane-hits").figure());
        assertStatus(Status.PASS, r.get("sphere-hits"));
    }

    @Test
    void run_stackOverflowInAShader_isThatChecksResult(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.solution(dir, false, Fixtures.RECURSING_PHONG);

        final Map<String, Result> r = run(impl, 5, "phong", "sphere-hits");

        assertStatus(Status.ERROR, r.get("phong"));
        assertTrue(r.get("phong").figure().startsWith("exception: java.lang.StackOverflowError at raytracer.shade.Phong"),
                r.get("phong").figure());
        assertStatus(Status.PASS, r.get("sphere-hits"));
    }

    @Test
    void run_outOfMemoryInAHitTest_isThatChecksResult(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.solution(dir, false, Fixtures.HOARDING_SPHERE);

        final Map<String, Result> r = run(impl, 10, "sphere-hits", "plane-hits");

        assertStatus(Status.ERROR, r.get("sphere-hits"));
        assertTrue(r.get("sphere-hits").figure().startsWith("exception: java.lang.OutOfMemoryError"),
                r.get("sphere-hits").figure());
        assertStatus(Status.PASS, r.get("plane-hits"));
    }
}
