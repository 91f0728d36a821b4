package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.image.Png;
import raytracer.provenance.Release;

@Tag("project")
class ShortRunJitTest {

    @TempDir
    Path dir;

    @Test
    void isShort_upToTheLimit() {
        assertTrue(ShortRunJit.isShort(640L * 480 * 4));
        assertTrue(ShortRunJit.isShort(ShortRunJit.SHORT_SAMPLES));
        assertFalse(ShortRunJit.isShort(ShortRunJit.SHORT_SAMPLES + 1));
    }

    @Test
    void startFor_otherSubcommandsAndHelp_startNothing() {
        assertNull(ShortRunJit.startFor(new String[] { "bench", "--quick" }));
        assertNull(ShortRunJit.startFor(new String[] { "--quiet", "check" }));
        assertNull(ShortRunJit.startFor(new String[] { "render", "--help" }));
    }

    @Test
    void main_shortRenderOfABigModel_compilesTheRenderWithoutC2() throws Exception {
        // A model above the limit: one triangle after a comment of that many bytes.
        final Path big = dir.resolve("big.obj");
        try (OutputStream out = Files.newOutputStream(big)) {
            final byte[] comment = new byte[1 << 20];
            Arrays.fill(comment, (byte) 'x');
            comment[0] = '#';
            comment[comment.length - 1] = '\n';
            for (long written = 0; written <= ShortRunJit.SHORT_MODEL_BYTES; written += comment.length)
                out.write(comment);
            out.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".getBytes(StandardCharsets.US_ASCII));
        }
        final Path child = dir.resolve("child.png"), here = dir.resolve("here.png");
        final String[] render = { "--model", big.toString(), "--width", "32", "--height", "24", "--quiet" };

        final String printed = main(child, render, "-XX:+PrintCompilation");
        final CliRun cli = new CliRun();
        assertEquals(RenderCommand.OK, cli.run(render[0], render[1], render[2], render[3], render[4], render[5], render[6],
                "-o", here.toString()), cli.errors());

        // Asked for once the scene was read and compiled: C2 read the comment, the render had C1 alone.
        assertTrue(printed.contains("excluded by CompileCommand"), "no method was kept from C2");
        assertArrayEquals(Png.read(here, new int[2]), Png.read(child, new int[2]));
    }

    @Test
    void main_shortRender_compilesWithoutC2AndGivesTheSamePixels() throws Exception {
        final Path child = dir.resolve("child.png"), here = dir.resolve("here.png");
        final String[] render = { "--width", "96", "--height", "72", "-s", "3", "--quiet" };

        // The JVM says which methods the directive kept from C2 when it prints its compilations.
        final String printed = main(child, render, "-XX:+PrintCompilation");
        final CliRun cli = new CliRun();
        final String[] args = new String[render.length + 2];
        System.arraycopy(render, 0, args, 0, render.length);
        args[render.length] = "-o";
        args[render.length + 1] = here.toString();
        assertEquals(RenderCommand.OK, cli.run(args), cli.errors());

        assertTrue(printed.contains("excluded by CompileCommand"), "no method was kept from C2");
        assertArrayEquals(Png.read(here, new int[2]), Png.read(child, new int[2]));
    }

    @Test
    void jarManifest_opensWhatThePolicyReaches() throws IOException {
        assertTrue(Files.readString(Path.of("pom.xml")).contains("<Add-Opens>" + Release.OPENS + "</Add-Opens>"),
                "pom.xml's manifest entries should open " + Release.OPENS);
    }

    @Test
    void main_withTheJarsOpens_asksWithoutThePlatformMBeanServer() throws Exception {
        // What the jar's manifest (Add-Opens) gives java -jar, given here on the command line.
        final String printed = main(dir.resolve("direct.png"), new String[] { "--width", "32", "--height", "24",
                "--quiet" }, "--add-opens", Release.OPENS + "=ALL-UNNAMED",
                "-XX:+PrintCompilation", "-verbose:class");

        assertTrue(printed.contains("excluded by CompileCommand"), "no method was kept from C2");
        assertFalse(printed.contains("com.sun.jmx.mbeanserver.JmxMBeanServer "), "the platform MBean server started");
    }

    @Test
    void main_usageErrorRightAway_leavesNoDirectiveFile() throws Exception {
        // The process exits while the policy's thread may still hold its temporary file.
        final Path tmp = Files.createDirectories(dir.resolve("tmp"));
        final String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        for (int i = 0; i < 4; i++) {
            final Process p = new ProcessBuilder(java, "-Djava.io.tmpdir=" + tmp, "-cp",
                    System.getProperty("java.class.path"), "raytracer.core.def.Main", "--width", "wide")
                    .redirectErrorStream(true).start();
            p.getInputStream().readAllBytes();
            assertTrue(p.waitFor(60, TimeUnit.SECONDS), "the command did not finish");
            assertEquals(RenderCommand.USAGE, p.exitValue());
        }

        try (Stream<Path> left = Files.list(tmp)) {
            assertEquals(List.of(), left.map(f -> f.getFileName().toString()).toList());
        }
    }

    /** Runs Main in a JVM of its own (the policy is a process's); returns what it printed. */
    private static String main(final Path png, final String[] render, final String... jvmOptions)
            throws IOException, InterruptedException {
        final List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.addAll(List.of(jvmOptions));
        command.addAll(List.of("-cp", System.getProperty("java.class.path"), "raytracer.core.def.Main"));
        command.addAll(List.of(render));
        command.addAll(List.of("-o", png.toString()));
        final Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        final String printed = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "the render did not finish");
        assertEquals(0, p.exitValue(), printed);
        return printed;
    }
}
