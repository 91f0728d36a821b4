package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.check.course.Status;
import raytracer.sandbox.Confinement;

/**
 * Realistic student defects, each the textbook solution with one class changed, each shown wrong on
 * the course's terms: the check must catch it, with a message that names the defect.
 */
@Tag("project")
class DefectsTest {

    @TempDir
    Path dir;

    @BeforeEach
    void confinable() {
        assumeTrue(Confinement.available(), "this Java has no security manager");
    }

    private Map<String, Result> run(final String source, final String... names) throws Exception {
        return CheckerTest.run(Fixtures.solution(dir, false, source), 20, true, names);
    }

    @Test
    void planeHitOnlyFromTheSideItsNormalFaces_failsPlaneHitsSayingBothSidesAreHit() throws Exception {
        final Map<String, Result> r = run("""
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
                        final Hit h = super.hitTest(ray, obj, tmin, tmax);
                        // if (denom > -EPS): a plane seen from behind its normal is not hit.
                        return h.hits() && h.getNormal().dot(ray.dir()) > -1e-5f ? Hit.No.get() : h;
                    }
                }
                """, "plane-hits", "plane-normal-side");

        CheckerTest.assertStatus(Status.FAIL, r.get("plane-hits"));
        assertTrue(r.get("plane-hits").figure().contains("a ray from below (along the normal) misses the plane: a plane "
                + "is hit from both sides"), r.get("plane-hits").figure());
        assertTrue(r.get("plane-normal-side").figure().contains("not hit from below"), r.get("plane-normal-side").figure());
    }

    /** The textbook reader with its vertices in a static list, as if it were a field of the class. */
    private static String staticListReader() throws Exception {
        return Fixtures.mutant("raytracer/core/OBJReader.java",
                "        final List<Point> vertices = new ArrayList<>();\n", "",
                "public class OBJReader {\n", "public class OBJReader {\n    private static final List<Point> vertices = new ArrayList<>();\n");
    }

    @Test
    void readerKeepingItsVerticesInAStaticList_failsTheSecondRead() throws Exception {
        final Map<String, Result> r = run(staticListReader(), "obj-reader-twice");

        CheckerTest.assertStatus(Status.FAIL, r.get("obj-reader-twice"));
        assertTrue(r.get("obj-reader-twice").figure().contains("the second file's triangle 1 has the box"),
                r.get("obj-reader-twice").figure());
        assertTrue(r.get("obj-reader-twice").figure().contains("in a static field?") || r.get("obj-reader-twice").figure()
                .contains("its own vertices, numbered from 1 in that file"), r.get("obj-reader-twice").figure());
    }

    @Test
    void staticListReader_checkedAloneOrAfterOthers_getsTheSameVerdicts() throws Exception {
        final Path classes = Fixtures.solution(dir, false, staticListReader());

        final Map<String, Result> alone = CheckerTest.run(classes, 20, true, "obj-reader");
        final Map<String, Result> after = CheckerTest.run(classes, 20, true, "obj-reader-twice", "obj-reader-file-name",
                "obj-reader");

        assertEquals(alone.get("obj-reader").status(), after.get("obj-reader").status(), after.get("obj-reader").figure());
        assertEquals(alone.get("obj-reader").figure(), after.get("obj-reader").figure());
    }

    @Test
    void bvhThatUsesTheObjectItIsGiven_isAskedAsTheCoursesRendererAsks() throws Exception {
        final Map<String, Result> r = run("""
                package raytracer.core.def;

                import raytracer.core.Hit;
                import raytracer.core.Obj;
                import raytracer.math.Ray;

                public class BVH extends TextbookBVH {
                    @Override
                    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
                        // The course's SimpleAccelerator passes the BVH itself; this one tests its box through it.
                        if (!obj.bbox().hit(ray, tmin, tmax).hits())
                            return Hit.No.get();
                        return super.hit(ray, obj, tmin, tmax);
                    }
                }
                """, "bvh-build", "bvh-termination", "bvh-empty");

        CheckerTest.assertStatus(Status.PASS, r.get("bvh-build"));
        CheckerTest.assertStatus(Status.PASS, r.get("bvh-termination"));
        CheckerTest.assertStatus(Status.PASS, r.get("bvh-empty"));
    }

    @Test
    void specularReflectionTurnedTheWrongWay_failsPhongNamingTheTerm() throws Exception {
        // The view direction reflected, but turned: -d in place of d.
        final Map<String, Result> r = run(Fixtures.mutant("raytracer/shade/Phong.java", "trace.getRay().dir().reflect(n)",
                "trace.getRay().dir().neg().reflect(n)"), "phong");

        CheckerTest.assertStatus(Status.FAIL, r.get("phong"));
        final String figure = r.get("phong").figure();
        assertTrue(figure.contains("the specular term is off (diffuse 0, so ambient and specular)"), figure);
        assertTrue(figure.contains("it matches the reflection turned the wrong way"), figure);
        assertFalse(figure.contains("the diffuse term is off"), figure);
    }

    @Test
    void readerFarSlowerThanTheProjects_failsEveryTimeAndSaysWhere() throws Exception {
        final Map<String, Result> r = run("""
                package raytracer.core;

                import java.io.InputStream;
                import raytracer.core.def.Accelerator;
                import raytracer.math.Vec3;

                public class OBJReader extends TextbookOBJReader {
                    public static void read(final String filename, final Accelerator accelerator, final Shader shader,
                            final float scale, final Vec3 translate) throws java.io.FileNotFoundException {
                        if (filename.contains("large")) {
                            while (true)
                                Thread.onSpinWait();
                        }
                        TextbookOBJReader.read(filename, accelerator, shader, scale, translate);
                    }
                }
                """, "read-200k");

        CheckerTest.assertStatus(Status.FAIL, r.get("read-200k"));
        final String figure = r.get("read-200k").figure();
        assertTrue(figure.matches("not done after [0-9.]+ s, more than 15× the [0-9.]+ s the project took for the same "
                + "check: your code loops or is very slow at OBJReader.read \\(OBJReader.java:[0-9]+\\).*"), figure);
    }

    @Test
    void bvhStartingAThreadPoolForEveryNode_isStoppedOrNamedNotTimedOut() throws Exception {
        // Each node's children are built on a pool of its own, which is never shut down.
        final Map<String, Result> r = run(Fixtures.mutant("raytracer/core/def/BVH.java",
                "        a.buildBVH();\n        b.buildBVH();\n",
                "        final java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(2);\n"
                        + "        try {\n            pool.submit(a::buildBVH).get();\n            pool.submit(b::buildBVH).get();\n"
                        + "        } catch (final Exception e) {\n            throw new IllegalStateException(e);\n        }\n"),
                "bvh-build", "bvh-parts");

        final String figure = r.get("bvh-build").figure();
        assertFalse(r.get("bvh-build").status() == Status.TIMEOUT && figure.contains("may only be slow"), figure);
        assertTrue(figure.contains("the check allows the submission at most 4096 threads at once")
                || figure.contains("threads running (") && figure.contains("your code started threads at BVH.buildBVH"),
                figure);
        CheckerTest.assertStatus(Status.PASS, r.get("bvh-parts"));
    }

    @Test
    void threePointPlaneOfTheOtherOrder_passesPlaneNormalSideUnderStrict() throws Exception {
        // (c − a) × (b − a): the course fixes no order, so the normal may point either way.
        final Map<String, Result> r = run(Fixtures.mutant("raytracer/geom/GeomFactory.java",
                "new Plane(b.sub(a).cross(c.sub(a)), a)", "new Plane(c.sub(a).cross(b.sub(a)), a)"),
                "plane-normal-side", "plane-hits");

        CheckerTest.assertStatus(Status.PASS, r.get("plane-normal-side"));
        CheckerTest.assertStatus(Status.PASS, r.get("plane-hits"));
    }

    @Test
    void bvhBuildingEachNodesChildrenOnAPoolItShutsDown_passes() throws Exception {
        // No defect: wasteful, as a course solution was, but the course's framework runs it (shutdown included).
        final Map<String, Result> r = run(Fixtures.mutant("raytracer/core/def/BVH.java",
                "        a.buildBVH();\n        b.buildBVH();\n",
                "        final java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(2);\n"
                        + "        pool.submit(a::buildBVH);\n        pool.submit(b::buildBVH);\n        pool.shutdown();\n"
                        + "        try {\n            pool.awaitTermination(1, java.util.concurrent.TimeUnit.MINUTES);\n"
                        + "        } catch (final InterruptedException e) {\n            Thread.currentThread().interrupt();\n"
                        + "        }\n"),
                "bvh-build", "bvh-structure");

        CheckerTest.assertStatus(Status.PASS, r.get("bvh-build"));
        CheckerTest.assertStatus(Status.PASS, r.get("bvh-structure"));
    }
}
