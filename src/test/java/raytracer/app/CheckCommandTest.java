package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import raytracer.check.Fixtures;

/** {@code check} from the command line: the project passes, a broken implementation fails by name, slips are usage errors. */
@Tag("project")
class CheckCommandTest {

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();

    /** The result and figure of the named check in the table. */
    private String row(final String check) {
        return cli.out().lines().map(String::strip).filter(l -> l.startsWith(check + " ") || l.contains(" " + check + " "))
                .map(l -> l.substring(l.indexOf(check + " ") + check.length()).strip()).findFirst().orElse("(no row)");
    }

    @Test
    void check_theProjectItself_passesEveryCheckAndWritesTheJson() throws Exception {
        final Path json = dir.resolve("report.json");

        assertEquals(RenderCommand.OK, cli.run("check", "--json", json.toString()), cli.out() + cli.errors());

        assertTrue(cli.out().contains("check: the course 22 passed, 0 failed; beyond it 17 passed, 0 failed ("), cli.out());
        final JsonNode report = new ObjectMapper().readTree(json.toFile());
        assertEquals(0, report.get("exitCode").asInt());
        assertEquals(22, report.get("summary").get("course").get("pass").asInt());
        assertEquals(17, report.get("summary").get("beyond").get("pass").asInt());
        assertEquals(39, report.get("checks").size());
        JsonNode picture = null;
        for (final JsonNode c : report.get("checks"))
            if (c.get("check").asText().equals("course-scene"))
                picture = c;
        assertEquals("course-scene", picture.get("check").asText());
        assertEquals("pass", picture.get("result").asText());
        assertTrue(picture.get("cites").asText().contains("reference image"), picture.toString());
    }

    @Test
    void check_textbookFloatSphere_failsTheSphereChecksBeyondTheCourse_andExitsOneOnlyWhenStrict() throws Exception {
        final Path impl = Fixtures.solution(dir, false, Fixtures.FLOAT_SPHERE);

        assertEquals(RenderCommand.OK, cli.run("check", "--impl", impl.toString(), "--timeout", "5",
                "--sections", "behaviour,robustness"), cli.errors());
        assertEquals(RenderCommand.FAILED, cli.run("check", "--impl", impl.toString(), "--timeout", "5", "--strict"),
                cli.errors());

        assertTrue(row("sphere-misses").matches("FAIL +[0-9,]+ of [0-9,]+ rays missed at 1e5 radii, .*"), cli.out());
        assertTrue(row("sphere-distance").startsWith("FAIL "), cli.out());
        assertTrue(row("mesh-leaks").startsWith("pass "), cli.out());
        // The textbook reader, a Scanner per line, is far slower than the project's; the row says by how much.
        assertTrue(row("read-200k").matches("(pass|FAIL) +([0-9.]+ s, project [0-9.]+ s \\([0-9.]+×|not done after ).*"),
                cli.out());
        assertTrue(cli.out().contains("\ncheck: "), cli.out());
    }

    @Test
    void check_modelTheProjectsReaderRejects_skipsThePictureNamingTheLine() throws Exception {
        // A reader of the course may take what the project's does not; there is then no expected picture.
        final Path model = dir.resolve("odd.obj");
        Files.writeString(model, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n");

        assertEquals(RenderCommand.OK, cli.run("check", "--model", model.toString(), "--sections", "fidelity"),
                cli.errors());

        assertTrue(row("course-scene").startsWith("skip      no expected picture: the project's reader rejects "),
                cli.out());
    }

    @Test
    void check_unknownSection_isAUsageErrorListingTheSections() {
        assertEquals(RenderCommand.USAGE, cli.run("check", "--sections", "api,speeed"));

        assertEquals("raytracer: --sections: 'speeed' is not a section; the sections are api, behaviour, robustness, "
                + "fidelity, speed\n", cli.errors());
    }

    @Test
    void check_emptySectionName_isAUsageError() {
        assertEquals(RenderCommand.USAGE, cli.run("check", "--sections", "api,"));

        assertTrue(cli.errors().contains("an empty name"), cli.errors());
    }

    @Test
    void check_missingImpl_isAUsageErrorNamingThePath() {
        final String missing = dir.resolve("no-such-impl").toString();

        assertEquals(RenderCommand.USAGE, cli.run("check", "--impl", missing));

        assertEquals("raytracer: --impl " + missing + ": no such file or directory\n", cli.errors());
    }

    @Test
    void check_implThatIsNoJar_isAUsageErrorNamingThePath() throws Exception {
        final Path text = Files.writeString(dir.resolve("impl.txt"), "not classes");

        assertEquals(RenderCommand.USAGE, cli.run("check", "--impl", text.toString()));

        assertEquals("raytracer: --impl " + text + ": not a folder, jar or zip\n", cli.errors());
    }

    @Test
    void check_implDirectoryOfSources_isCompiled_andAnErrorIsShownAsJavacShowsIt() throws Exception {
        Files.createDirectories(dir.resolve("src/raytracer/geom"));
        Files.writeString(dir.resolve("src/raytracer/geom/Sphere.java"),
                "package raytracer.geom;\n\nclass Sphere extends BBoxedPrimitive {\n}\n");

        assertEquals(RenderCommand.FAILED, cli.run("check", "--impl", dir.resolve("src").toString(), "--sections", "api"));

        assertTrue(cli.out().contains("\nraytracer/geom/Sphere.java:3:1: error: raytracer.geom.Sphere is not abstract and "
                + "does not override abstract method hitTest"), cli.out());
        assertTrue(cli.out().contains("\n    class Sphere extends BBoxedPrimitive {\n    ^\n"), cli.out());
    }

    @Test
    void check_unknownSymbol_errorKeepsJavacsDetailBelowTheCaret() throws Exception {
        Files.createDirectories(dir.resolve("src/raytracer/geom"));
        Files.writeString(dir.resolve("src/raytracer/geom/GeomFactory.java"),
                "package raytracer.geom;\n\npublic class GeomFactory {\n    float e = raytracer.math.Constants.EPSX;\n}\n");

        assertEquals(RenderCommand.FAILED, cli.run("check", "--impl", dir.resolve("src").toString(), "--sections", "api"));

        assertTrue(cli.out().contains("raytracer/geom/GeomFactory.java:4:39: error: cannot find symbol\n"
                + "        float e = raytracer.math.Constants.EPSX;\n"
                + "                                          ^\n  symbol:   variable EPSX\n"), cli.out());
    }

    @Test
    void check_folderWithoutSources_saysSoWithoutCompiling() throws Exception {
        final Path empty = Files.createDirectories(dir.resolve("empty"));

        assertEquals(RenderCommand.USAGE, cli.run("check", empty.toString()));

        assertEquals("raytracer: " + empty + ": nothing to grade: no impl sources or classes of the course (GeomFactory.java, "
                + "Plane.java, Sphere.java, ShaderFactory.java, CheckerBoard.java, Phong.java, OBJReader.java, BVH.java) in "
                + "it, nor under its impl, src/impl/java, src/main/java, src, bin or other folders\n", cli.errors());
    }

    @Test
    void check_timeoutNotANumber_isAUsageErrorNamingTheValue() {
        assertEquals(RenderCommand.USAGE, cli.run("check", "--timeout", "soon"));

        assertEquals(1, cli.errors().lines().count(), cli.errors());
        assertTrue(cli.errors().contains("'soon'") && cli.errors().contains("--timeout"), cli.errors());
    }

    @Test
    void check_timeoutZero_isAUsageErrorNamingTheValue() {
        assertEquals(RenderCommand.USAGE, cli.run("check", "--timeout", "0"));

        assertTrue(cli.errors().startsWith("raytracer: --timeout 0"), cli.errors());
    }

    @Test
    void check_missingReference_isAUsageErrorNamingTheFile() {
        final String missing = dir.resolve("nothing.png").toString();

        assertEquals(RenderCommand.USAGE, cli.run("check", "--reference", missing));

        assertTrue(cli.errors().contains(missing), cli.errors());
    }

    @Test
    void check_jsonIntoMissingDirectory_isAUsageErrorBeforeAnyCheck() {
        final String target = dir.resolve("no-such-dir/report.json").toString();

        assertEquals(RenderCommand.USAGE, cli.run("check", "--json", target));

        assertTrue(cli.errors().startsWith("raytracer: --json " + target + ": the directory "), cli.errors());
        assertEquals("", cli.out());
    }

    @Test
    void check_submissionsFolder_checksEachAndWritesATableCsvAndJson() throws Exception {
        final Path all = dir.resolve("submissions");
        Fixtures.solutionSources(all.resolve("alice/impl"), false);
        Fixtures.solutionSources(all.resolve("bob/impl"), false, """
                package raytracer.geom;

                class Plane {
                    int broken = "text";
                }
                """);
        final Path points = dir.resolve("points.txt");
        Files.writeString(points, "# a point per API package\nraytracer.core = 1\nraytracer.math = 2.5\n");
        final Path csv = dir.resolve("grades.csv"), json = dir.resolve("grades.json");

        final int code = cli.run("check", "--submissions", all.toString(), "--sections", "api", "--points",
                points.toString(), "--csv", csv.toString(), "--json", json.toString());

        assertEquals(RenderCommand.FAILED, code, cli.out() + cli.errors());
        assertTrue(cli.out().contains("[1/2] alice: the course 5 passed, 0 failed"), cli.out());
        assertTrue(cli.out().contains("[2/2] bob: the course 3 passed, 2 failed"), cli.out());
        assertTrue(cli.out().matches("(?s).*\nalice +graded +5/5 +0/0 +3.5 of 3.5 +0\n.*"), cli.out());
        final List<String> rows = Files.readAllLines(csv);
        assertEquals("submission,result,problem,course_passed,course_checks,beyond_passed,beyond_checks,points_earned,"
                + "points_possible,exit_code,notes,course:raytracer.core,course:raytracer.core:figure,"
                + "course:raytracer.core.def,course:raytracer.core.def:figure,course:raytracer.geom,"
                + "course:raytracer.geom:figure,course:raytracer.math,course:raytracer.math:figure,course:raytracer.shade,"
                + "course:raytracer.shade:figure", rows.get(0));
        assertTrue(rows.get(1).startsWith("alice,graded,,5,5,0,0,3.5,3.5,0,,pass,\"14 classes, 47 members\",pass,"), rows.get(1));
        assertTrue(rows.get(2).startsWith("bob,graded,,3,5,0,0,2.5,3.5,1,\"did not compile: GeomFactory, Plane, OBJReader\",FAIL,"),
                rows.get(2));
        final JsonNode report = new ObjectMapper().readTree(json.toFile());
        assertEquals("alice", report.get("submissions").get(0).get("submission").asText());
        assertEquals(3.5, report.get("submissions").get(0).get("points").get("earned").asDouble());
        assertTrue(report.get("submissions").get(1).get("compileErrors").toString()
                .contains("\"impl/raytracer/geom/Plane.java:4:18: incompatible types"), report.toString());
    }

    @Test
    void check_pointsFileWithAnUnknownCheck_isAUsageErrorNamingItsLine() throws Exception {
        final Path points = dir.resolve("points.txt");
        Files.writeString(points, "phong = 2\nnot-a-check = 1\n");

        assertEquals(RenderCommand.USAGE, cli.run("check", "--points", points.toString()));

        assertTrue(cli.errors().contains(points + ":2: 'not-a-check' is not a check"), cli.errors());
    }

    @Test
    void check_totalTimeout_endsTheChecksStillToRun() throws Exception {
        final Path impl = Fixtures.solution(dir, false, Fixtures.HANGING_BVH);

        final int code = cli.run("check", "--impl", impl.toString(), "--sections", "behaviour", "--timeout", "30",
                "--total-timeout", "3");

        assertEquals(RenderCommand.FAILED, code, cli.out() + cli.errors());
        assertTrue(cli.out().contains("the time for all checks ran out"), cli.out());
    }
}
