package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.check.course.Status;

/** Broken implementations, each graded on the checks it breaks and some it does not. */
class CheckerTest {

    private static Map<String, Result> run(final Path impl, final double timeout, final String... names)
            throws Exception {
        final Map<String, Result> byName = new LinkedHashMap<>();
        for (final Result r : Checker.run(new Checker.Options(impl, null, null, timeout, Double.POSITIVE_INFINITY, null), List.of(names)))
            byName.put(r.name(), r);
        assertEquals(Set.of(names), byName.keySet(), "every check has its result");
        return byName;
    }

    private static void assertStatus(final Status expected, final Result r) {
        assertEquals(expected, r.status(), r.name() + ": " + r.figure());
    }

    @Test
    void run_floatSphere_failsTheSphereRobustnessChecks(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.compile(dir, Fixtures.FLOAT_SPHERE);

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
        assertStatus(Status.PASS, r.get("plane-grazing"));
    }

    @Test
    void run_factoryWithOtherSignatures_namesTheMembersInTheApiCheck(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.compile(dir, Fixtures.OTHER_FACTORY);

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
    void run_buildBvhNeverReturns_timesOutThoseChecksAndGoesOn(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.compile(dir, Fixtures.HANGING_BVH);

        final Map<String, Result> r = run(impl, 2, "bvh-parts", "bvh-build", "bvh-termination", "sphere-hits");

        assertStatus(Status.PASS, r.get("bvh-parts"));
        assertStatus(Status.TIMEOUT, r.get("bvh-build"));
        assertEquals("time-out after 2 s", r.get("bvh-build").figure());
        assertStatus(Status.TIMEOUT, r.get("bvh-termination"));
        assertStatus(Status.PASS, r.get("sphere-hits"));
    }

    @Test
    void run_systemExitInACheck_isThatChecksResult(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.compile(dir, Fixtures.EXITING_PLANE);

        final Map<String, Result> r = run(impl, 5, "plane-hits", "sphere-hits", "plane-uv", "triangle-hits");

        // The plane also prints a forged protocol line; it must not count.
        assertStatus(Status.ERROR, r.get("plane-hits"));
        assertEquals("exited with status 3", r.get("plane-hits").figure());
        assertStatus(Status.PASS, r.get("sphere-hits"));
        assertStatus(Status.ERROR, r.get("plane-uv"));
        assertStatus(Status.PASS, r.get("triangle-hits"));
    }

    @Test
    void run_stackOverflowInAShader_isThatChecksResult(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.compile(dir, Fixtures.RECURSING_PHONG);

        final Map<String, Result> r = run(impl, 5, "phong", "sphere-hits");

        assertStatus(Status.ERROR, r.get("phong"));
        assertTrue(r.get("phong").figure().startsWith("exception: java.lang.StackOverflowError at raytracer.shade.Phong"),
                r.get("phong").figure());
        assertStatus(Status.PASS, r.get("sphere-hits"));
    }

    @Test
    void run_outOfMemoryInAHitTest_isThatChecksResult(@TempDir final Path dir) throws Exception {
        final Path impl = Fixtures.compile(dir, Fixtures.HOARDING_SPHERE);

        final Map<String, Result> r = run(impl, 10, "sphere-hits", "plane-hits");

        assertStatus(Status.ERROR, r.get("sphere-hits"));
        assertTrue(r.get("sphere-hits").figure().startsWith("exception: java.lang.OutOfMemoryError"),
                r.get("sphere-hits").figure());
        assertStatus(Status.PASS, r.get("plane-hits"));
    }
}
