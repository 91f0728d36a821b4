package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The command line's manners: quiet when asked, options in any place, short clear words for common slips. */
@Tag("project")
class CliMannersTest {

    @TempDir
    Path dir;

    private final CliRun cli = new CliRun();

    @Test
    void run_quietBeforeTheSubcommand_rendersAndPrintsNothing() throws Exception {
        final Path png = dir.resolve("q.png");

        assertEquals(RenderCommand.OK, cli.run("--quiet", "render", "--width", "8", "--height", "6", "-o", png.toString()),
                cli.errors());

        assertTrue(Files.exists(png));
        assertEquals("", cli.out() + cli.errors());
    }

    @Test
    void run_oneThread_isSingular() {
        assertEquals(RenderCommand.OK, cli.run("--width", "8", "--height", "6", "-t", "1", "-o", dir.resolve("t.png").toString()),
                cli.errors());

        assertTrue(cli.out().contains(", 1 thread, "), cli.out());
    }

    @Test
    void run_objFileAsScene_suggestsModel() throws Exception {
        final Path obj = Files.writeString(dir.resolve("bunny.obj"), "v 0 0 0\n".repeat(1000));

        assertEquals(RenderCommand.USAGE, cli.run(obj.toString(), "-o", dir.resolve("x.png").toString()));

        assertEquals(1, cli.errors().lines().count(), cli.errors());
        assertTrue(cli.errors().contains("render it with --model"), cli.errors());
        assertTrue(cli.errors().length() < 200, cli.errors());
    }

    @Test
    void run_outputIsADirectory_saysSo() throws Exception {
        final Path d = Files.createDirectory(dir.resolve("adir"));

        assertEquals(RenderCommand.USAGE, cli.run("-o", d.toString()));

        assertTrue(cli.errors().contains("it is a directory"), cli.errors());
    }

    @Test
    void run_misspeltSubcommand_namesTheSubcommands() {
        assertEquals(RenderCommand.USAGE, cli.run("rendr"));

        assertTrue(cli.errors().contains("nor a subcommand: render, info, bench, check, help"), cli.errors());
    }

    @Test
    void run_benchHelp_listsItsOptions() {
        assertEquals(RenderCommand.OK, cli.run("bench", "--help"));

        assertTrue(cli.out().contains("--quick") && cli.out().contains("--scene=NAME") && cli.out().contains("--out=DIR"),
                cli.out());
    }
}
