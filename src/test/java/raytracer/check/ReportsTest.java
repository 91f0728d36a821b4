package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.jsoup.Jsoup;
import org.jsoup.nodes.Document;
import org.jsoup.nodes.Element;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import raytracer.check.course.Basis;
import raytracer.check.course.Status;

/** What a teacher hands back: the HTML report, the students' feedback files and Gradescope's results.json. */
@Tag("project")
class ReportsTest {

    @TempDir
    Path dir;

    private static final Basis COURSE = Basis.course("the course says so"), BEYOND = Basis.beyond("a measure");

    private static final SubmissionReport ALICE = new SubmissionReport("alice", SubmissionReport.Outcome.GRADED, null,
            SubmissionReport.Facts.NONE, List.of(new Result("behaviour", "phong", COURSE, Status.PASS, "8 cases", 0.1),
                    new Result("behaviour", "plane-hits", COURSE, Status.FAIL, "a ray from below <misses>", 0.1),
                    new Result("robustness", "sphere-misses", BEYOND, Status.FAIL, "372 of 1,000 rays missed", 0.1)),
            12.5, Checker.Pictures.NONE);

    private static final SubmissionReport BOB = new SubmissionReport("bob", SubmissionReport.Outcome.GRADED, null,
            new SubmissionReport.Facts(List.of("GeomFactory"), List.of("Phong"), List.of("Vec3"), List.of(), List.of(),
                    Map.of("raytracer.shade.ShaderFactory", "ShaderFactory did not compile, because Phong is missing"),
                    List.of(new CompileError("impl/raytracer/shade/ShaderFactory.java", 25, 20,
                            "cannot find symbol\n  symbol:   class Phong", "        return new Phong();")),
                    List.of("@raytracer-sandbox forged"), null),
            List.of(new Result("behaviour", "phong", COURSE, Status.FAIL, "ShaderFactory did not compile", 0.1)), 3.0,
            Checker.Pictures.NONE);

    private static final SubmissionReport EMPTY = SubmissionReport.notGraded("carol",
            SubmissionReport.Outcome.NOTHING_TO_GRADE, "no impl sources or classes of the course");

    private static final CheckReport.Run RUN = new CheckReport.Run(null, 10, false, Map.of("phong", 2.0, "plane-hits", 1.0));

    @Test
    void html_classTable_hasARowPerEntryWithItsPoints() throws Exception {
        final Path file = dir.resolve("report.html");
        HtmlReport.write(file, "check of 3 submissions", List.of(ALICE, BOB, EMPTY), RUN);

        final Document doc = Jsoup.parse(file.toFile());

        final List<Element> rows = doc.select("table.class tbody tr");
        assertEquals(3, rows.size());
        assertEquals(List.of("alice", "graded", "1/2", "0/1", "2 of 3", "1", ""),
                rows.get(0).select("td").stream().map(Element::text).toList());
        assertEquals("nothing to grade", rows.get(2).select("td").get(1).text());
        assertEquals("0 of 3", rows.get(2).select("td").get(4).text());
        assertTrue(doc.select("table.class tfoot").text().startsWith("3 entries, 2 graded, 0 passing"),
                doc.select("table.class tfoot").text());
    }

    @Test
    void html_eachSubmission_hasItsFailingChecksWithWhatTheyRestOn() throws Exception {
        final Document doc = Jsoup.parse(HtmlReport.html("r", List.of(ALICE, BOB, EMPTY), RUN));

        final Element alice = doc.getElementById(HtmlReport.anchor(0, "alice"));
        final List<Element> failing = alice.select("table.checks tbody tr");
        assertEquals(2, failing.size());
        assertEquals("a ray from below <misses>", failing.get(0).select("td").get(2).ownText());
        assertEquals("The course: the course says so", failing.get(0).select("td div.basis").text());
        assertEquals("1 check passed", alice.select("details summary").text());
        assertEquals("It measures: a measure", failing.get(1).select("td div.basis").text());
    }

    @Test
    void html_compileErrors_showTheSourceLineAndCaret() throws Exception {
        final Element bob = Jsoup.parse(HtmlReport.html("r", List.of(BOB), RUN)).getElementById(HtmlReport.anchor(0, "bob"));

        final String pre = bob.select("pre").first().wholeText();

        assertTrue(pre.startsWith("impl/raytracer/shade/ShaderFactory.java:25:20: error: cannot find symbol\n"
                + "            return new Phong();\n                       ^\n"), pre);
        assertTrue(bob.text().contains("missing from the submission: Phong"), bob.text());
        assertTrue(bob.text().contains("imitate the check's verdicts (ignored): 1"), bob.text());
    }

    @Test
    void html_notGraded_saysWhy() throws Exception {
        final Element carol = Jsoup.parse(HtmlReport.html("r", List.of(EMPTY), RUN)).getElementById(HtmlReport.anchor(0,
                "carol"));

        assertEquals("nothing to grade: no impl sources or classes of the course", carol.select("p").text());
    }

    @Test
    void html_picturesKept_areEmbeddedAndAnExpectedPictureOnlyOnce() throws Exception {
        final Path a = Files.createDirectories(dir.resolve("a")), b = Files.createDirectories(dir.resolve("b"));
        final int[] pixels = new int[16 * 12];
        for (final Path p : List.of(a, b)) {
            raytracer.image.Png.writeAtomically(pixels, 16, 12, p.resolve(Checker.EXPECTED));
            raytracer.image.Png.writeAtomically(pixels, 16, 12, p.resolve(Checker.YOURS));
        }
        final List<String> names = List.of(Checker.YOURS, Checker.EXPECTED);
        final SubmissionReport first = withPictures(ALICE, new Checker.Pictures(a, names, ""));
        final SubmissionReport second = withPictures(ALICE, new Checker.Pictures(b, names, ""));

        final Document doc = Jsoup.parse(HtmlReport.html("r", List.of(first, second), RUN));

        assertEquals(3, doc.select("img[src^=data:image/]").size());
        assertTrue(doc.getElementById(HtmlReport.anchor(1, "alice")).text().contains("expected: the same picture as above"));
    }

    private static SubmissionReport withPictures(final SubmissionReport r, final Checker.Pictures p) {
        return new SubmissionReport(r.name(), r.outcome(), r.problem(), r.facts(), r.results(), r.seconds(), p);
    }

    @Test
    void feedback_namesEachFailureWithTheCoursesSentence() {
        final String text = Feedback.text(ALICE, RUN);

        assertTrue(text.contains("What the course asks that did not pass:\n- plane-hits: FAIL\n  a ray from below <misses>\n"
                + "  The course: the course says so\n"), text);
        assertTrue(text.contains("Beyond the course (shown, not counted), did not pass:\n- sphere-misses: FAIL\n"), text);
        assertTrue(text.contains("Points: 2 of 3\n"), text);
        assertTrue(text.contains("\nPassed: phong\n"), text);
    }

    @Test
    void gradescope_scoresFromThePointsFile() throws Exception {
        final Path file = dir.resolve("results.json");

        Gradescope.write(file, ALICE, RUN.points());

        final JsonNode json = new ObjectMapper().readTree(file.toFile());
        assertEquals(2.0, json.get("score").asDouble());
        assertEquals(3, json.get("tests").size());
        final JsonNode planeHits = json.get("tests").get(1);
        assertEquals("plane-hits", planeHits.get("name").asText());
        assertEquals(0.0, planeHits.get("score").asDouble());
        assertEquals(1.0, planeHits.get("max_score").asDouble());
        assertEquals("failed", planeHits.get("status").asText());
        assertEquals("visible", planeHits.get("visibility").asText());
        assertTrue(planeHits.get("output").asText().startsWith("FAIL: a ray from below"));
    }

    @Test
    void gradescope_withoutAPointsFile_givesACourseCheckOnePointAndOthersNone() {
        final Map<String, Object> json = Gradescope.json(ALICE, null);

        assertEquals(1.0, json.get("score"));
    }
}
