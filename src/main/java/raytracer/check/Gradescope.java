package raytracer.check;

import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.nio.file.Path;

import raytracer.check.course.Status;

/**
 * A submission's results in the layout of Gradescope's autograder results.json (which other graders
 * read too): the total {@code score}, and {@code tests[]}, each with {@code name}, {@code score},
 * {@code max_score}, {@code status}, {@code output} and {@code visibility}. The points are the
 * {@code --points} file's; without one, each check of what the course asks is worth 1 and those beyond
 * it nothing.
 */
public final class Gradescope {

    private Gradescope() {
    }

    /** The points a check is worth. */
    static double worth(final Result r, final Map<String, Double> points) {
        return points != null ? points.getOrDefault(r.name(), 0.0) : r.course() ? 1 : 0;
    }

    static Map<String, Object> json(final SubmissionReport r, final Map<String, Double> points) {
        final Map<String, Object> json = new LinkedHashMap<>();
        final List<Map<String, Object>> tests = new ArrayList<>();
        double score = 0;
        for (final Result x : r.results()) {
            final double max = worth(x, points), got = x.status() == Status.PASS ? max : 0;
            score += got;
            final Map<String, Object> t = new LinkedHashMap<>();
            t.put("name", x.name());
            t.put("score", got);
            t.put("max_score", max);
            t.put("status", x.status() == Status.PASS ? "passed" : "failed");
            t.put("output", CheckReport.word(x.status()) + ": " + x.figure() + "\n" + (x.course() ? "The course: "
                    : "Beyond the course: ") + x.basis().text());
            t.put("visibility", "visible");
            tests.add(t);
        }
        json.put("score", score);
        json.put("output", r.graded() ? CheckReport.summary(r.results()).substring("check: ".length())
                : r.outcome().word() + ": " + r.problem());
        json.put("tests", tests);
        return json;
    }

    /** Writes the file, replacing it only by a complete one. */
    public static void write(final Path file, final SubmissionReport r, final Map<String, Double> points)
            throws IOException {
        CheckReport.writeJson(file, json(r, points));
    }
}
