package raytracer.check;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import raytracer.check.course.Status;
import raytracer.image.AtomicFile;

/** The results as a table a person reads, a one-line summary, an exit code and JSON for scripts. */
public final class Report {

    /** Figures longer than this are cut in the table; the JSON has them whole. */
    private static final int FIGURE_WIDTH = 96;

    private Report() {
    }

    /** The word the table and the JSON use for a status. */
    public static String word(final Status s) {
        return switch (s) {
            case PASS -> "pass";
            case FAIL -> "FAIL";
            case ERROR -> "ERROR";
            case TIMEOUT -> "TIME-OUT";
            case SKIP -> "skip";
        };
    }

    /**
     * The table: the checks of what the course asks first, then, under their own heading, those
     * beyond the course, which count only under --strict.
     */
    public static String table(final List<Result> results) {
        int section = "section".length(), name = "check".length();
        for (final Result r : results) {
            section = Math.max(section, r.section().length());
            name = Math.max(name, r.name().length());
        }
        final String row = "%-" + section + "s  %-" + name + "s  %-8s  %s%n";
        final StringBuilder b = new StringBuilder();
        for (final boolean course : new boolean[] { true, false }) {
            final List<Result> part = results.stream().filter(r -> r.course() == course).toList();
            if (part.isEmpty())
                continue;
            b.append(course ? "what the course asks\n" : "beyond the course (shown, counted only with --strict)\n");
            b.append(String.format(Locale.ROOT, row, "section", "check", "result", "figure"));
            String last = null;
            for (final Result r : part) {
                final String figure = r.figure().length() <= FIGURE_WIDTH ? r.figure()
                        : r.figure().substring(0, FIGURE_WIDTH - 1) + "…";
                // The section is named once, where it starts.
                b.append(String.format(Locale.ROOT, row, r.section().equals(last) ? "" : r.section(), r.name(),
                        word(r.status()), figure));
                last = r.section();
            }
        }
        return b.toString();
    }

    private static Map<Status, Integer> counts(final List<Result> results) {
        final Map<Status, Integer> counts = new EnumMap<>(Status.class);
        for (final Status s : Status.values())
            counts.put(s, 0);
        for (final Result r : results)
            counts.merge(r.status(), 1, Integer::sum);
        return counts;
    }

    /** "47 passed, 2 failed, 1 timed out": passed and failed always, the others when there are any. */
    private static String tally(final List<Result> results) {
        final Map<Status, Integer> n = counts(results);
        final List<String> parts = new ArrayList<>(List.of(n.get(Status.PASS) + " passed", n.get(Status.FAIL) + " failed"));
        if (n.get(Status.TIMEOUT) > 0)
            parts.add(n.get(Status.TIMEOUT) + " timed out");
        if (n.get(Status.ERROR) > 0)
            parts.add(n.get(Status.ERROR) + (n.get(Status.ERROR) == 1 ? " error" : " errors"));
        if (n.get(Status.SKIP) > 0)
            parts.add(n.get(Status.SKIP) + " skipped");
        return String.join(", ", parts);
    }

    /** "check: the course 20 passed, 0 failed; beyond it 11 passed, 1 failed". */
    public static String summary(final List<Result> results) {
        final List<Result> course = results.stream().filter(Result::course).toList();
        final List<Result> beyond = results.stream().filter(r -> !r.course()).toList();
        final List<String> parts = new ArrayList<>();
        if (!course.isEmpty())
            parts.add("the course " + tally(course));
        if (!beyond.isEmpty())
            parts.add("beyond it " + tally(beyond));
        return "check: " + String.join("; ", parts);
    }

    /**
     * 0 when nothing that counts failed, timed out or broke (skips are no failures), 1 otherwise: the
     * checks of the course count, those beyond it only when strict.
     */
    public static int exitCode(final List<Result> results, final boolean strict) {
        final Map<Status, Integer> n = counts(results.stream().filter(r -> strict || r.course()).toList());
        return n.get(Status.FAIL) + n.get(Status.ERROR) + n.get(Status.TIMEOUT) == 0 ? 0 : 1;
    }

    /** The same as the table, whole, as JSON; the file is replaced only by a complete one. */
    public static void writeJson(final Path file, final String implementation, final double timeoutSeconds,
            final boolean strict, final List<Result> results) throws IOException {
        final byte[] bytes = json(implementation, timeoutSeconds, strict, results);
        AtomicFile.write(file, out -> {
            out.write(bytes);
            out.write('\n');
        });
    }

    /** The JSON, to a stream (standard output). */
    public static void writeJson(final PrintStream out, final String implementation, final double timeoutSeconds,
            final boolean strict, final List<Result> results) throws IOException {
        out.write(json(implementation, timeoutSeconds, strict, results));
        out.println();
        out.flush();
    }

    private static byte[] json(final String implementation, final double timeoutSeconds, final boolean strict,
            final List<Result> results) throws IOException {
        final Map<String, Object> json = new LinkedHashMap<>();
        json.put("implementation", implementation);
        json.put("timeoutSeconds", timeoutSeconds);
        final Map<String, Object> summary = new LinkedHashMap<>();
        for (final boolean course : new boolean[] { true, false }) {
            final Map<String, Object> part = new LinkedHashMap<>();
            counts(results.stream().filter(r -> r.course() == course).toList())
                    .forEach((s, n) -> part.put(word(s).toLowerCase(Locale.ROOT), n));
            summary.put(course ? "course" : "beyond", part);
        }
        json.put("summary", summary);
        json.put("strict", strict);
        json.put("exitCode", exitCode(results, strict));
        final List<Map<String, String>> checks = new ArrayList<>();
        for (final Result r : results) {
            final Map<String, String> c = new LinkedHashMap<>();
            c.put("section", r.section());
            c.put("check", r.name());
            c.put("result", word(r.status()).toLowerCase(Locale.ROOT));
            c.put("figure", r.figure());
            c.put("basis", r.course() ? "course" : "beyond");
            c.put(r.course() ? "cites" : "measures", r.basis().text());
            checks.add(c);
        }
        json.put("checks", checks);
        return new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsBytes(json);
    }
}
