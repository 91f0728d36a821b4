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
import raytracer.sandbox.CourseLayout;

/** The report of many submissions: a table a row each, CSV for a spreadsheet, JSON for scripts. */
public final class BatchReport {

    private BatchReport() {
    }

    /** "submission  result  course  beyond  points  exit  notes": a row per entry. */
    public static String table(final List<SubmissionReport> rows, final Map<String, Double> points,
            final boolean strict) {
        final List<String[]> cells = new ArrayList<>();
        cells.add(points == null ? new String[] { "submission", "result", "course", "beyond", "exit", "notes" }
                : new String[] { "submission", "result", "course", "beyond", "points", "exit", "notes" });
        for (final SubmissionReport r : rows) {
            final List<String> row = new ArrayList<>(List.of(r.name(), r.outcome().word(),
                    r.graded() ? CheckReport.passed(r.results(), true) : "-",
                    r.graded() ? CheckReport.passed(r.results(), false) : "-"));
            if (points != null)
                row.add(CheckReport.number(r.earned(points)) + " of "
                        + CheckReport.number(possible(points, r)));
            row.add(r.outcome() == SubmissionReport.Outcome.SKIPPED ? "-" : Integer.toString(r.exitCode(strict)));
            row.add(notes(r));
            cells.add(row.toArray(String[]::new));
        }
        final int[] width = new int[cells.get(0).length];
        for (final String[] row : cells)
            for (int i = 0; i < row.length - 1; i++)
                width[i] = Math.max(width[i], row[i].length());
        final StringBuilder b = new StringBuilder();
        for (final String[] row : cells) {
            final StringBuilder line = new StringBuilder();
            for (int i = 0; i < row.length; i++)
                line.append(i < row.length - 1 ? String.format(Locale.ROOT, "%-" + width[i] + "s  ", row[i]) : row[i]);
            b.append(line.toString().stripTrailing()).append('\n');
        }
        return b.toString();
    }

    /** The points all checks could earn; those of the catalog's checks when the submission was not graded. */
    static double possible(final Map<String, Double> points, final SubmissionReport r) {
        return r.graded() ? r.results().stream().mapToDouble(x -> points.getOrDefault(x.name(), 0.0)).sum()
                : points.values().stream().mapToDouble(Double::doubleValue).sum();
    }

    /** What a reader should know beside the counts: why it was not graded, what it lacks, what was left out. */
    public static String notes(final SubmissionReport r) {
        if (!r.graded())
            return r.problem();
        final SubmissionReport.Facts f = r.facts();
        final List<String> notes = new ArrayList<>();
        if (!f.missing().isEmpty())
            notes.add("missing: " + String.join(", ", f.missing()));
        if (!f.notCompiled().isEmpty())
            notes.add("did not compile: " + String.join(", ", CourseLayout.IMPL.stream()
                    .filter(f.notCompiled()::containsKey).map(CourseLayout::simpleName).toList()));
        if (!f.frameworkCopies().isEmpty())
            notes.add(f.frameworkCopies().size() + " framework copies left out");
        if (!f.toolClashes().isEmpty())
            notes.add(f.toolClashes().size() + " classes named like the tool's left out");
        if (!f.forged().isEmpty())
            notes.add(f.forged().size() + " forged verdict lines ignored");
        return String.join("; ", notes);
    }

    /**
     * A header and a row per entry: its result, counts and points, its notes, then each check's result
     * word and figure. The header marks each check's columns as the course's ("course:phong") or beyond
     * it ("beyond:sphere-misses"); every cell is one line.
     */
    public static void writeCsv(final Path file, final List<SubmissionReport> rows, final Map<String, Double> points,
            final boolean strict) throws IOException {
        final Map<String, Boolean> checks = new LinkedHashMap<>();
        for (final SubmissionReport r : rows)
            for (final Result x : r.results())
                checks.putIfAbsent(x.name(), x.course());
        final StringBuilder b = new StringBuilder("submission,result,problem,course_passed,course_checks,"
                + "beyond_passed,beyond_checks,points_earned,points_possible,exit_code,notes");
        checks.forEach((name, course) -> {
            final String column = (course ? "course:" : "beyond:") + name;
            b.append(',').append(cell(column)).append(',').append(cell(column + ":figure"));
        });
        b.append('\n');
        for (final SubmissionReport r : rows) {
            final List<Result> results = r.results();
            final long coursePassed = results.stream().filter(x -> x.course() && x.status() == Status.PASS).count();
            final long courseChecks = results.stream().filter(Result::course).count();
            final long beyondPassed = results.stream().filter(x -> !x.course() && x.status() == Status.PASS).count();
            b.append(cell(r.name())).append(',').append(r.outcome().word()).append(',')
                    .append(cell(r.graded() ? "" : r.problem())).append(',')
                    .append(r.graded() ? coursePassed : "").append(',').append(r.graded() ? courseChecks : "").append(',')
                    .append(r.graded() ? beyondPassed : "").append(',')
                    .append(r.graded() ? results.size() - courseChecks : "").append(',')
                    .append(points == null ? "" : CheckReport.number(r.earned(points))).append(',')
                    .append(points == null ? "" : CheckReport.number(possible(points, r))).append(',')
                    .append(r.outcome() == SubmissionReport.Outcome.SKIPPED ? "" : Integer.toString(r.exitCode(strict)))
                    .append(',').append(cell(r.graded() ? notes(r) : ""));
            for (final String name : checks.keySet()) {
                final Result x = results.stream().filter(y -> y.name().equals(name)).findFirst().orElse(null);
                b.append(',').append(x == null ? "" : CheckReport.word(x.status())).append(',')
                        .append(x == null ? "" : cell(x.figure()));
            }
            b.append('\n');
        }
        final byte[] bytes = b.toString().getBytes(StandardCharsets.UTF_8);
        AtomicFile.write(file, out -> out.write(bytes));
    }

    /** One entry's report as JSON: its outcome and facts, and, when graded, its results as {@link CheckReport#json} has them. */
    public static Map<String, Object> json(final SubmissionReport r, final CheckReport.Run run) {
        final Map<String, Object> one = new LinkedHashMap<>();
        one.put("submission", r.name());
        one.put("outcome", r.outcome().word());
        one.put("problem", r.problem());
        final SubmissionReport.Facts f = r.facts();
        one.put("implClasses", f.impl());
        one.put("missing", f.missing());
        one.put("notCompiled", f.notCompiled());
        one.put("compileErrors", f.compileErrors().stream().map(CompileError::oneLine).toList());
        one.put("frameworkCopiesLeftOut", f.frameworkCopies());
        one.put("toolClassesLeftOut", f.toolClashes());
        one.put("testsLeftOut", f.testsLeftOut());
        one.put("forgedLines", f.forged().size());
        if (r.graded())
            one.putAll(CheckReport.json(run, r.results()));
        else
            one.put("exitCode", r.exitCode(run.strict()));
        return one;
    }

    /** A CSV field: quoted where it must be, on one line. */
    private static String cell(final String s) {
        final String line = s == null ? "" : s.replace("\r\n", " ").replace('\n', ' ').replace('\r', ' ');
        return line.contains(",") || line.contains("\"") ? "\"" + line.replace("\"", "\"\"") + "\"" : line;
    }
}
