package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;

import org.jsoup.Jsoup;
import org.jsoup.nodes.Document;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.check.Fixtures;

/** check --submissions on a folder as teachers find them: every entry a row, whatever it holds, and nothing lost. */
@Tag("project")
class BatchCheckTest {

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();

    private static void zip(final Path folder, final Path archive) throws IOException {
        try (OutputStream out = Files.newOutputStream(archive); ZipOutputStream zip = new ZipOutputStream(out);
                Stream<Path> files = Files.walk(folder)) {
            for (final Path f : files.filter(Files::isRegularFile).toList()) {
                zip.putNextEntry(new ZipEntry(folder.relativize(f).toString().replace('\\', '/')));
                zip.write(Files.readAllBytes(f));
                zip.closeEntry();
            }
        }
    }

    /** The table's row of the entry, its cells split on runs of two spaces. */
    private List<String> row(final String name) {
        return cli.out().lines().filter(l -> l.startsWith(name + " ")).map(l -> List.of(l.split(" {2,}"))).findFirst()
                .orElse(List.of());
    }

    @Test
    void check_submissionsOfEveryKind_areARowEachAndEarnOnlyWhatTheyHold() throws Exception {
        final Path all = Files.createDirectories(dir.resolve("submissions"));
        Fixtures.solutionSources(all.resolve("alice/impl"), false);
        Files.createDirectories(all.resolve("bob"));
        Fixtures.solutionSources(dir.resolve("carol/src"), false);
        zip(dir.resolve("carol"), all.resolve("carol.jar"));
        Fixtures.solutionSources(dir.resolve("dave/impl"), false);
        Files.delete(dir.resolve("dave/impl/raytracer/shade/Phong.java"));
        zip(dir.resolve("dave"), all.resolve("dave.zip"));
        Files.writeString(all.resolve("erin.jar"), "not a jar");
        Files.writeString(all.resolve("notes.txt"), "to grade by Friday");
        final Path csv = dir.resolve("grades.csv");

        final int code = cli.run("check", "--submissions", all.toString(), "--sections", "api", "--csv", csv.toString());

        assertEquals(RenderCommand.FAILED, code, cli.out() + cli.errors());
        assertEquals(List.of("alice", "graded", "5/5", "0/0", "0"), row("alice"));
        assertEquals("nothing to grade", row("bob").get(1));
        assertEquals(List.of("carol.jar", "graded", "5/5", "0/0", "0"), row("carol.jar"));
        assertEquals(List.of("dave.zip", "graded", "4/5", "0/0", "1", "missing: Phong; did not compile: ShaderFactory"),
                row("dave.zip"));
        assertEquals(List.of("erin.jar", "unreadable", "-", "-", "1", "not a readable jar or zip (zip END header not found)"),
                row("erin.jar"));
        assertEquals(List.of("notes.txt", "skipped", "-", "-", "-", "not a folder, jar or zip"), row("notes.txt"));
        assertEquals(7, Files.readAllLines(csv).size(), "a header and a row per entry");
    }

    @Test
    void check_batchInterrupted_keepsEverySubmissionCheckedAndNoTemporaryFolder() throws Exception {
        final Path all = Files.createDirectories(dir.resolve("submissions"));
        Fixtures.solutionSources(all.resolve("a-first/impl"), false);
        Fixtures.solutionSources(all.resolve("b-hangs/impl"), false, Fixtures.HANGING_BVH);
        final Path csv = dir.resolve("grades.csv"), tmp = Files.createDirectories(dir.resolve("tmp"));
        final String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        final Process p = new ProcessBuilder(java, "-Djava.io.tmpdir=" + tmp, "-cp", System.getProperty("java.class.path"),
                "raytracer.core.def.Main", "check", "--submissions", all.toString(), "--sections", "api,behaviour",
                "--timeout", "60", "--csv", csv.toString()).redirectErrorStream(true).start();
        final List<String> lines = new ArrayList<>();
        try (BufferedReader out = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
            for (String line = out.readLine(); line != null && !line.startsWith("[1/2]"); line = out.readLine())
                lines.add(line);
            // The second submission's BVH never returns: the batch is stopped in the middle of it, as Ctrl-C would.
            Thread.sleep(3000);
            p.destroy();
            assertTrue(p.waitFor(30, TimeUnit.SECONDS), "the batch did not end");
        }

        final List<String> rows = Files.readAllLines(csv);
        assertEquals(2, rows.size(), String.join("\n", lines));
        assertTrue(rows.get(1).startsWith("a-first,graded,"), rows.get(1));
        try (Stream<Path> left = Files.list(tmp)) {
            assertEquals(List.of(), left.toList(), "temporary folders left behind");
        }
    }

    @Test
    void check_htmlWithoutOut_embedsTheCourseScenesPictures() throws Exception {
        final Path all = Files.createDirectories(dir.resolve("submissions"));
        Fixtures.solutionSources(all.resolve("alice/impl"), false);
        final Path html = dir.resolve("report.html");

        final int code = cli.run("check", "--submissions", all.toString(), "--sections", "fidelity", "--html",
                html.toString());

        assertEquals(RenderCommand.OK, code, cli.out() + cli.errors());
        final Document doc = Jsoup.parse(html.toFile());
        assertEquals(List.of("yours", "expected", "where they differ: warm brighter, cool darker than expected, faint up "
                + "to 8 levels, green boxes around few differences", "the worst places enlarged: yours, expected, the "
                + "difference"), doc.select("figure figcaption").eachText());
        assertEquals(4, doc.select("figure img[src^=data:image/]").size());
    }
}
