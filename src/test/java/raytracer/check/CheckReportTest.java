package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import raytracer.check.course.Basis;
import raytracer.check.course.Protocol;
import raytracer.check.course.Status;
import raytracer.check.course.Verdict;

@Tag("project")
class CheckReportTest {

    private static final Basis COURSE = Basis.course("the course says so"), BEYOND = Basis.beyond("a measure");
    private static final List<Result> RESULTS = List.of(new Result("api", "raytracer.math", COURSE, Status.PASS, "9 classes", 0.5),
            new Result("behaviour", "phong", COURSE, Status.FAIL, "1 of 6 cases failed: \"quoted\" \\ and ü", 0.5),
            new Result("behaviour", "bvh-build", COURSE, Status.TIMEOUT, "time-out after 10 s", 0.5),
            new Result("speed", "read-200k", BEYOND, Status.SKIP, "no model", 0.5),
            new Result("robustness", "sphere-misses", BEYOND, Status.FAIL, "286 of 1,000 rays missed", 0.5));

    @Test
    void summary_countsTheCourseAndBeyondApart() {
        assertEquals("check: the course 1 passed, 1 failed, 1 timed out; beyond it 0 passed, 1 failed, 1 skipped",
                CheckReport.summary(RESULTS));
    }

    @Test
    void exitCode_skipsAreNoFailures() {
        assertEquals(0, CheckReport.exitCode(List.of(RESULTS.get(0), RESULTS.get(3)), false));
        assertEquals(1, CheckReport.exitCode(RESULTS, false));
    }

    @Test
    void exitCode_failureBeyondTheCourse_countsOnlyWhenStrict() {
        final List<Result> beyondFails = List.of(RESULTS.get(0), RESULTS.get(4));

        assertEquals(0, CheckReport.exitCode(beyondFails, false));
        assertEquals(1, CheckReport.exitCode(beyondFails, true));
    }

    @Test
    void table_namesEachSectionOnceAndCutsLongFigures() {
        final List<Result> long_ = List.of(new Result("robustness", "x", BEYOND, Status.FAIL, "y".repeat(300), 0.5));

        final String table = CheckReport.table(RESULTS.subList(0, 3), false);

        assertEquals(5, table.lines().count(), table);
        assertTrue(table.lines().skip(4).findFirst().orElseThrow().startsWith("           "), table);
        assertTrue(CheckReport.table(long_, false).lines().allMatch(l -> l.length() < 130));
    }

    @Test
    void table_showsTheChecksBeyondTheCourseUnderTheirOwnHeading() {
        final List<String> lines = CheckReport.table(RESULTS, false).lines().toList();

        assertEquals("what the course asks", lines.get(0));
        assertEquals("beyond the course (shown, counted only with --strict)", lines.get(5));
        assertTrue(lines.get(7).startsWith("speed"), String.join("\n", lines));
    }

    @Test
    void table_strict_saysTheChecksBeyondTheCourseCount() {
        assertEquals("beyond the course (counted: --strict)", CheckReport.table(RESULTS, true).lines().toList().get(5));
    }

    @Test
    void writeJson_escapesFiguresAndHoldsTheSummary(@TempDir final Path dir) throws Exception {
        final Path file = dir.resolve("r.json");

        final Map<String, Object> report = CheckReport.header();
        report.putAll(CheckReport.json(new CheckReport.Run(null, 2.5, false, Map.of("phong", 2.0, "raytracer.math", 1.5)), RESULTS));
        CheckReport.writeJson(file, report);

        final JsonNode json = new ObjectMapper().readTree(file.toFile());
        assertEquals(CheckReport.SCHEMA, json.get("schema").asText());
        assertTrue(json.get("tool").asText().startsWith("raytracer "));
        assertNull(json.get("implementation").textValue());
        assertEquals(1, json.get("exitCode").asInt());
        assertEquals(1, json.get("summary").get("course").get("TIME-OUT").asInt());
        assertEquals(1, json.get("summary").get("beyond").get("FAIL").asInt());
        assertEquals(1.5, json.get("points").get("earned").asDouble());
        assertEquals(3.5, json.get("points").get("possible").asDouble());
        assertEquals(0.5, json.get("checks").get(0).get("seconds").asDouble());
        assertEquals("FAIL", json.get("checks").get(1).get("result").asText());
        assertEquals("1 of 6 cases failed: \"quoted\" \\ and ü", json.get("checks").get(1).get("figure").asText());
        assertEquals("the course says so", json.get("checks").get(1).get("cites").asText());
        assertEquals("a measure", json.get("checks").get(4).get("measures").asText());
    }

    @Test
    void protocol_figureWithLineBreaks_comesBackOnOneLine() {
        final String line = Protocol.encode(new Verdict(Status.FAIL, "first\nsecond\tthird", 1.5));

        assertEquals(1, line.lines().count());
        assertEquals(new Verdict(Status.FAIL, "first second third", 1.5), Protocol.decode(line));
    }

    @Test
    void protocol_lineWithoutAVerdict_isRefused() {
        assertThrows(IllegalArgumentException.class, () -> Protocol.decode("printed by the implementation"));
    }

    @Test
    void cutShort_failureLongerThanTheTable_isGivenInFull() {
        final String longFigure = "exception: " + "x".repeat(200);
        final List<Result> results = List.of(new Result("fidelity", "course-scene", COURSE, Status.ERROR, longFigure, 1),
                new Result("behaviour", "phong", COURSE, Status.PASS, "y".repeat(200), 1));

        assertEquals("in full:\n  course-scene: " + longFigure + "\n", CheckReport.cutShort(results));
    }

    @Test
    void protocol_numbers_comeBackByName() {
        final Verdict v = Verdict.fail("2 of 6 cases failed: a, b").with("cases", 6).with("failed", 2);

        final Verdict back = Protocol.decode(Protocol.encode(v));

        assertEquals(Map.of("cases", 6.0, "failed", 2.0), back.numbers());
        assertEquals("2 of 6 cases failed: a, b", back.figure());
    }

    @Test
    void writeJson_numbers_countsAsIntegers(@TempDir final Path dir) throws Exception {
        final Path file = dir.resolve("r.json");
        final Result r = new Result("fidelity", "course-scene", COURSE, Status.PASS, "0 of 4 pixels", 0.1,
                Map.of("pixels", 4.0, "ratio", 1.5));

        CheckReport.writeJson(file, CheckReport.json(new CheckReport.Run(null, 2.5, false, null), List.of(r)));

        final JsonNode numbers = new ObjectMapper().readTree(file.toFile()).get("checks").get(0).get("numbers");
        assertTrue(numbers.get("pixels").isIntegralNumber(), numbers.toString());
        assertEquals(1.5, numbers.get("ratio").doubleValue());
    }
}
