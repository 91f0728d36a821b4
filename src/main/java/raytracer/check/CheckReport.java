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
import raytracer.provenance.Release;

/** The results as a table a person reads, a one-line summary, an exit code and JSON for scripts. */
public final class CheckReport {

    /** Figures longer than this are cut in the table; the JSON has them whole. */
    private static final int FIGURE_WIDTH = 96;

    private CheckReport() {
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
     * The checks that did not pass whose figure the table cut, each in full on lines of its own; ""
     * when there are none.
     */
    public static String cutShort(final List<Result> results) {
        final StringBuilder b = new StringBuilder();
        for (final Result r : results)
            if (r.status() != Status.PASS && r.figure().length() > FIGURE_WIDTH)
                b.append(b.length() == 0 ? "in full:\n" : "").append("  ").append(r.name()).append(": ")
                        .append(r.figure()).append('\n');
        return b.toString();
    }

    /**
     * The table: the checks of what the course asks first, then, under their own heading, those
     * beyond the course, which count only under --strict (and the heading says whether they do).
     */
    public static String table(final List<Result> results, final boolean strict) {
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
            b.append(course ? "what the course asks\n" : strict ? "beyond the course (counted: --strict)\n"
                    : "beyond the course (shown, counted only with --strict)\n");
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

    /** The version of the JSON's layout, described in docs/check-json.md. */
    public static final String SCHEMA = "raytracer-check/4";

    /** What the JSON of one run holds besides its results; confined: whether submitted code ran under the security manager. */
    public record Run(String implementation, double timeoutSeconds, boolean strict, Map<String, Double> points,
            boolean confined) {

        /** A confined run. */
        public Run(final String implementation, final double timeoutSeconds, final boolean strict,
                final Map<String, Double> points) {
            this(implementation, timeoutSeconds, strict, points, true);
        }
    }

    /** The same as the table, whole, as JSON; the file is replaced only by a complete one. */
    public static void writeJson(final Path file, final Object json) throws IOException {
        final byte[] bytes = bytes(json);
        AtomicFile.write(file, out -> {
            out.write(bytes);
            out.write('\n');
        });
    }

    /** The JSON, to a stream (standard output). */
    public static void writeJson(final PrintStream out, final Object json) throws IOException {
        out.write(bytes(json));
        out.println();
        out.flush();
    }

    private static byte[] bytes(final Object json) throws IOException {
        return new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsBytes(json);
    }

    /** The top of every JSON: its schema and the tool that wrote it. */
    public static Map<String, Object> header() {
        final Map<String, Object> json = new LinkedHashMap<>();
        json.put("schema", SCHEMA);
        json.put("tool", Release.version());
        return json;
    }

    /** One run's report as JSON: the results whole, with numbers as numbers. */
    public static Map<String, Object> json(final Run run, final List<Result> results) {
        final Map<String, Object> json = new LinkedHashMap<>();
        json.put("implementation", run.implementation());
        json.put("confined", run.confined());
        json.put("timeoutSeconds", run.timeoutSeconds());
        json.put("strict", run.strict());
        final Map<String, Object> summary = new LinkedHashMap<>();
        for (final boolean course : new boolean[] { true, false }) {
            final Map<String, Object> part = new LinkedHashMap<>();
            counts(results.stream().filter(r -> r.course() == course).toList()).forEach((s, n) -> part.put(word(s), n));
            summary.put(course ? "course" : "beyond", part);
        }
        json.put("summary", summary);
        if (run.points() != null) {
            final Map<String, Object> points = new LinkedHashMap<>();
            points.put("earned", earned(run.points(), results));
            points.put("possible", results.stream().mapToDouble(r -> run.points().getOrDefault(r.name(), 0.0)).sum());
            json.put("points", points);
        }
        json.put("exitCode", exitCode(results, run.strict()));
        final List<Map<String, Object>> checks = new ArrayList<>();
        for (final Result r : results) {
            final Map<String, Object> c = new LinkedHashMap<>();
            c.put("section", r.section());
            c.put("check", r.name());
            c.put("result", word(r.status()));
            c.put("figure", r.figure());
            c.put("seconds", Double.isNaN(r.seconds()) ? null : r.seconds());
            final Map<String, Object> numbers = new LinkedHashMap<>();
            r.numbers().forEach((k, v) -> numbers.put(k, jsonNumber(v)));
            c.put("numbers", numbers);
            c.put("basis", r.course() ? "course" : "beyond");
            c.put(r.course() ? "cites" : "measures", r.basis().text());
            if (run.points() != null)
                c.put("points", r.status() == Status.PASS ? run.points().getOrDefault(r.name(), 0.0) : 0.0);
            checks.add(c);
        }
        json.put("checks", checks);
        return json;
    }

    /** The points of the checks that passed. */
    public static double earned(final Map<String, Double> points, final List<Result> results) {
        return results.stream().filter(r -> r.status() == Status.PASS).mapToDouble(r -> points.getOrDefault(r.name(), 0.0))
                .sum();
    }

    /** A count as an integer, anything else as it is; null for what is not a number. */
    private static Object jsonNumber(final double x) {
        if (!Double.isFinite(x))
            return null;
        return x == Math.rint(x) && Math.abs(x) < 0x1p53 ? (Object) (long) x : (Object) x;
    }

    /** 3 for 3.0, 2.5 for 2.5: points as a person writes them. */
    public static String number(final double x) {
        return x == Math.rint(x) ? Long.toString((long) x) : Double.toString(x);
    }

    /** "18/18": of the course's (or the other) checks, how many passed of how many. */
    public static String passed(final List<Result> results, final boolean course) {
        final List<Result> part = results.stream().filter(r -> r.course() == course).toList();
        return part.stream().filter(r -> r.status() == Status.PASS).count() + "/" + part.size();
    }
}
