package raytracer.check;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Base64;
import java.util.Comparator;
import java.util.HashMap;
import java.util.HexFormat;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import javax.imageio.ImageIO;

import raytracer.check.course.Status;
import raytracer.image.AtomicFile;
import raytracer.provenance.Release;

/**
 * The report a teacher hands back, as one HTML file that needs nothing else (its style inline, its
 * pictures embedded): the class table with totals, then per submission what it holds, its compile
 * errors with their source lines, each check that did not pass with the course's sentence it rests on,
 * and its pictures of the course scene (theirs, the expected one, where they differ, with the legend).
 */
public final class HtmlReport {

    private static final String STYLE = """
            body { font: 14px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 70em; color: #222; }
            h1 { font-size: 1.5em; } h2 { margin-top: 2.5em; border-top: 1px solid #ccc; padding-top: 1em; }
            table { border-collapse: collapse; margin: 0.5em 0; } td, th { padding: 0.2em 0.7em; text-align: left;
            vertical-align: top; border-bottom: 1px solid #eee; } th { background: #f3f3f3; }
            .pass { color: #176117; } .FAIL, .ERROR, .TIME-OUT { color: #a01010; font-weight: bold; } .skip { color: #777; }
            .meta, .basis { color: #666; font-size: 0.9em; } div.basis { margin-top: 0.3em; } pre { background: #f7f7f7; padding: 0.7em; overflow-x: auto; }
            figure { display: inline-block; margin: 0 1em 1em 0; } figcaption { color: #555; font-size: 0.9em; }
            img { border: 1px solid #ccc; max-width: 100%; } .notes { color: #7a4b00; }
            table.class td:nth-child(-n+6), table.checks td:nth-child(-n+2) { white-space: nowrap; }
            """;

    private HtmlReport() {
    }

    /** Writes the report of these submissions, replacing the file only by a complete one. */
    public static void write(final Path file, final String title, final List<SubmissionReport> rows,
            final CheckReport.Run run) throws IOException {
        final byte[] bytes = html(title, rows, run).getBytes(StandardCharsets.UTF_8);
        AtomicFile.write(file, out -> out.write(bytes));
    }

    static String html(final String title, final List<SubmissionReport> rows, final CheckReport.Run run)
            throws IOException {
        final StringBuilder b = new StringBuilder("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n")
                .append("<title>").append(esc(title)).append("</title>\n<style>").append(STYLE).append("</style>\n")
                .append("</head>\n<body>\n<h1>").append(esc(title)).append("</h1>\n<p class=\"meta\">")
                .append(esc(Release.version())).append(" · time limit ").append(number(run.timeoutSeconds()))
                .append(" s per check · ").append(run.strict() ? "the checks beyond the course count (--strict)"
                        : "only what the course asks counts").append(run.confined() ? ""
                                : " · <strong>submitted code ran unconfined, with the grader's rights</strong>")
                .append("</p>\n");
        classTable(b, rows, run);
        final Map<String, String> pictures = new HashMap<>();
        for (int i = 0; i < rows.size(); i++)
            submission(b, i, rows.get(i), run, pictures);
        return b.append("</body>\n</html>\n").toString();
    }

    private static void classTable(final StringBuilder b, final List<SubmissionReport> rows, final CheckReport.Run run) {
        final Map<String, Double> points = run.points();
        b.append("<table class=\"class\">\n<thead><tr><th>submission</th><th>result</th><th>the course</th>"
                + "<th>beyond it</th>").append(points == null ? "" : "<th>points</th>")
                .append("<th>exit</th><th>notes</th></tr></thead>\n<tbody>\n");
        int graded = 0, passing = 0;
        double sum = 0;
        for (int i = 0; i < rows.size(); i++) {
            final SubmissionReport r = rows.get(i);
            b.append("<tr><td><a href=\"#").append(anchor(i, r.name())).append("\">").append(esc(r.name()))
                    .append("</a></td><td>").append(esc(r.outcome().word())).append("</td><td>")
                    .append(r.graded() ? CheckReport.passed(r.results(), true) : "–").append("</td><td>")
                    .append(r.graded() ? CheckReport.passed(r.results(), false) : "–").append("</td>");
            if (points != null)
                b.append("<td>").append(CheckReport.number(r.earned(points))).append(" of ")
                        .append(CheckReport.number(BatchReport.possible(points, r))).append("</td>");
            b.append("<td>").append(r.outcome() == SubmissionReport.Outcome.SKIPPED ? "–" : r.exitCode(run.strict()))
                    .append("</td><td class=\"notes\">").append(esc(BatchReport.notes(r))).append("</td></tr>\n");
            if (r.graded()) {
                graded++;
                passing += r.exitCode(run.strict()) == 0 ? 1 : 0;
                sum += points == null ? 0 : r.earned(points);
            }
        }
        b.append("</tbody>\n<tfoot><tr><td colspan=\"").append(points == null ? 6 : 7).append("\">")
                .append(rows.size()).append(rows.size() == 1 ? " entry, " : " entries, ").append(graded)
                .append(" graded, ").append(passing).append(" passing what counts");
        if (points != null && graded > 0)
            b.append(", ").append(String.format(Locale.ROOT, "%.1f", sum / graded)).append(" points on average");
        b.append("</td></tr></tfoot>\n</table>\n");
    }

    private static void submission(final StringBuilder b, final int index, final SubmissionReport r,
            final CheckReport.Run run, final Map<String, String> pictures) throws IOException {
        b.append("<section id=\"").append(anchor(index, r.name())).append("\">\n<h2>").append(esc(r.name())).append("</h2>\n");
        if (!r.graded()) {
            b.append("<p><strong>").append(esc(r.outcome().word())).append(":</strong> ").append(esc(r.problem()))
                    .append("</p>\n</section>\n");
            return;
        }
        final SubmissionReport.Facts f = r.facts();
        b.append("<p>").append(esc(CheckReport.summary(r.results()).substring("check: ".length())))
                .append(run.points() == null ? "" : "; " + CheckReport.number(r.earned(run.points())) + " of "
                        + CheckReport.number(BatchReport.possible(run.points(), r)) + " points")
                .append(String.format(Locale.ROOT, " (%.1f s)", r.seconds())).append("</p>\n");
        fact(b, "missing from the submission", String.join(", ", f.missing()));
        fact(b, "did not compile", String.join("; ", f.notCompiled().values()));
        fact(b, "copies of the framework left out (the tool's are used)", String.join(", ", f.frameworkCopies()));
        fact(b, "left out, named like the tool's own classes", String.join(", ", f.toolClashes()));
        fact(b, "lines printed that imitate the check's verdicts (ignored)", f.forged().isEmpty() ? ""
                : Integer.toString(f.forged().size()));
        if (!f.compileErrors().isEmpty()) {
            b.append("<h3>compile errors</h3>\n<pre>");
            for (final CompileError e : f.compileErrors())
                b.append(esc(e.shown()));
            b.append("</pre>\n");
        }
        // What the course asks first: it is what counts.
        final List<Result> bad = r.results().stream().filter(x -> x.status() != Status.PASS)
                .sorted(Comparator.comparing((Result x) -> !x.course())).toList();
        if (!bad.isEmpty()) {
            b.append("<h3>what did not pass</h3>\n<table class=\"checks\"><thead><tr><th>check</th><th>result</th>"
                    + "<th>what it found, and what it rests on</th></tr></thead>\n<tbody>\n");
            for (final Result x : bad)
                b.append("<tr><td>").append(esc(x.name())).append("<br><span class=\"basis\">")
                        .append(x.course() ? "the course" : "beyond the course").append("</span></td><td class=\"")
                        .append(CheckReport.word(x.status())).append("\">").append(CheckReport.word(x.status()))
                        .append("</td><td>").append(esc(x.figure())).append("<div class=\"basis\">")
                        .append(x.course() ? "The course: " : "It measures: ").append(esc(x.basis().text()))
                        .append("</div></td></tr>\n");
            b.append("</tbody></table>\n");
        }
        final List<Result> good = r.results().stream().filter(x -> x.status() == Status.PASS).toList();
        if (!good.isEmpty()) {
            b.append("<details><summary>").append(good.size()).append(good.size() == 1 ? " check" : " checks")
                    .append(" passed</summary>\n<ul>\n");
            for (final Result x : good)
                b.append("<li>").append(esc(x.name())).append(": ").append(esc(x.figure())).append("</li>\n");
            b.append("</ul></details>\n");
        }
        pictures(b, r.pictures(), pictures);
        b.append("</section>\n");
    }

    private static void fact(final StringBuilder b, final String what, final String value) {
        if (!value.isEmpty())
            b.append("<p class=\"notes\">").append(esc(what)).append(": ").append(esc(value)).append("</p>\n");
    }

    /** The course scene's pictures; an expected picture shown before (by its bytes) is referred to, not embedded again. */
    private static void pictures(final StringBuilder b, final Checker.Pictures kept, final Map<String, String> shown)
            throws IOException {
        if (kept.dir() == null)
            return;
        b.append("<h3>the course scene</h3>\n");
        for (final String name : kept.written()) {
            final Path file = kept.dir().resolve(name);
            final byte[] png = Files.readAllBytes(file);
            final String hash = hash(png);
            final String caption = caption(name);
            if (name.equals(Checker.EXPECTED) && shown.containsKey(hash)) {
                b.append("<p>expected: the same picture as <a href=\"#").append(shown.get(hash)).append("\">above</a></p>\n");
                continue;
            }
            final String id = "picture-" + hash.substring(0, 12) + "-" + name.replace(".png", "");
            if (name.equals(Checker.EXPECTED))
                shown.putIfAbsent(hash, id);
            final boolean photo = name.equals(Checker.YOURS) || name.equals(Checker.EXPECTED);
            b.append("<figure id=\"").append(id).append("\"><img alt=\"").append(esc(caption)).append("\" src=\"data:image/")
                    .append(photo ? "jpeg" : "png").append(";base64,")
                    .append(Base64.getEncoder().encodeToString(photo ? jpeg(file) : png)).append("\"><figcaption>")
                    .append(esc(caption)).append("</figcaption></figure>\n");
        }
        if (!kept.missing().isEmpty())
            b.append("<p class=\"notes\">not there: ").append(esc(kept.missing())).append("</p>\n");
    }

    private static String caption(final String name) {
        return switch (name) {
            case Checker.YOURS -> "yours";
            case Checker.EXPECTED -> "expected";
            case Checker.DIFFERENCE -> "where they differ: warm brighter, cool darker than expected, faint up to "
                    + Checker.PIXEL_LEVELS + " levels, green boxes around few differences";
            case Checker.CROPS -> "the worst places enlarged: yours, expected, the difference";
            default -> name;
        };
    }

    /** The picture as JPEG: a rendered picture is a photograph to the eye, and a tenth of its PNG's size. */
    private static byte[] jpeg(final Path png) throws IOException {
        final BufferedImage image = ImageIO.read(png.toFile());
        final BufferedImage rgb = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        rgb.getGraphics().drawImage(image, 0, 0, null);
        final ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(rgb, "jpeg", out);
        return out.toByteArray();
    }

    private static String hash(final byte[] bytes) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes));
        } catch (final NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }

    /** An id for a submission's section: its place in the table, and its name with what an id may not hold replaced. */
    static String anchor(final int index, final String name) {
        return "submission-" + (index + 1) + "-" + name.replaceAll("[^A-Za-z0-9_.-]", "_");
    }

    private static String number(final double x) {
        return x == Math.rint(x) ? Long.toString((long) x) : Double.toString(x);
    }

    static String esc(final String s) {
        if (s == null)
            return "";
        final StringBuilder b = new StringBuilder(s.length());
        for (final char c : s.toCharArray())
            switch (c) {
                case '<' -> b.append("&lt;");
                case '>' -> b.append("&gt;");
                case '&' -> b.append("&amp;");
                case '"' -> b.append("&quot;");
                default -> b.append(c);
            }
        return b.toString();
    }
}
