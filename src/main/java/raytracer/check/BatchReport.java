package raytracer.check;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import raytracer.check.course.Status;
import raytracer.image.AtomicFile;

/** The report of many submissions: a table a row each, CSV for a spreadsheet, JSON for scripts. */
public final class BatchReport {

    /** One submission: its results, or why it has none (its sources did not compile). */
    public record Row(String name, List<Result> results, String compileError) {
    }

    private BatchReport() {
    }

    /** "submission  course  beyond  points  exit": a row per submission. */
    public static String table(final List<Row> rows, final Map<String, Double> points) {
        int width = "submission".length();
        for (final Row r : rows)
            width = Math.max(width, r.name().length());
        final String format = "%-" + width + "s  %-7s %-7s " + (points == null ? "" : "%-7s ") + "%s%n";
        final StringBuilder b = new StringBuilder();
        b.append(points == null ? String.format(Locale.ROOT, format, "submission", "course", "beyond", "exit")
                : String.format(Locale.ROOT, format, "submission", "course", "beyond", "points", "exit"));
        for (final Row r : rows) {
            final String exit = r.compileError() != null ? "does not compile" : Integer.toString(CheckReport.exitCode(r.results(), false));
            final String course = r.compileError() != null ? "-" : CheckReport.passed(r.results(), true);
            final String beyond = r.compileError() != null ? "-" : CheckReport.passed(r.results(), false);
            b.append(points == null ? String.format(Locale.ROOT, format, r.name(), course, beyond, exit)
                    : String.format(Locale.ROOT, format, r.name(), course, beyond,
                            r.compileError() != null ? "0" : CheckReport.number(CheckReport.earned(points, r.results())), exit));
        }
        return b.toString();
    }

    /** A header and a row per submission: counts, points, exit code, then each check's result word. */
    public static void writeCsv(final Path file, final List<Row> rows, final Map<String, Double> points)
            throws IOException {
        final List<String> checks = new ArrayList<>();
        for (final Row r : rows)
            for (final Result x : r.results())
                if (!checks.contains(x.name()))
                    checks.add(x.name());
        final StringBuilder b = new StringBuilder("submission,course_passed,course_checks,beyond_passed,beyond_checks,"
                + "points,exit_code,compile_error");
        for (final String c : checks)
            b.append(',').append(c);
        b.append('\n');
        for (final Row r : rows) {
            final long coursePassed = r.results().stream().filter(x -> x.course() && x.status() == Status.PASS).count();
            final long courseChecks = r.results().stream().filter(Result::course).count();
            final long beyondPassed = r.results().stream().filter(x -> !x.course() && x.status() == Status.PASS).count();
            final long beyondChecks = r.results().size() - courseChecks;
            b.append(cell(r.name())).append(',').append(coursePassed).append(',').append(courseChecks).append(',')
                    .append(beyondPassed).append(',').append(beyondChecks).append(',')
                    .append(points == null ? "" : CheckReport.number(CheckReport.earned(points, r.results()))).append(',')
                    .append(r.compileError() != null ? "" : Integer.toString(CheckReport.exitCode(r.results(), false))).append(',')
                    .append(r.compileError() == null ? "" : cell(r.compileError()));
            for (final String c : checks)
                b.append(',').append(r.results().stream().filter(x -> x.name().equals(c)).findFirst()
                        .map(x -> CheckReport.word(x.status())).orElse(""));
            b.append('\n');
        }
        final byte[] bytes = b.toString().getBytes(StandardCharsets.UTF_8);
        AtomicFile.write(file, out -> out.write(bytes));
    }

    /** Every submission's report, as {@link CheckReport#json} has one, with its name; a compile error instead of results. */
    public static List<Map<String, Object>> json(final List<Row> rows, final CheckReport.Run run) {
        final List<Map<String, Object>> all = new ArrayList<>();
        for (final Row r : rows) {
            final Map<String, Object> one = new LinkedHashMap<>();
            one.put("submission", r.name());
            if (r.compileError() != null)
                one.put("compileError", r.compileError());
            else
                one.putAll(CheckReport.json(new CheckReport.Run(r.name(), run.timeoutSeconds(), run.strict(), run.points()), r.results()));
            all.add(one);
        }
        return all;
    }

    /** A CSV field, quoted where it must be. */
    private static String cell(final String s) {
        return s.contains(",") || s.contains("\"") || s.contains("\n") ? "\"" + s.replace("\"", "\"\"") + "\"" : s;
    }
}
