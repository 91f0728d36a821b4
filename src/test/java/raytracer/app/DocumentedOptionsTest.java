package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

/** Every option of render and info is described in docs/cli.md. */
@Tag("project")
class DocumentedOptionsTest {

    private static List<String> undocumented(final Object command) throws IOException {
        final String reference = Files.readString(Path.of("docs", "cli.md"));
        return new CommandLine(command).getCommandSpec().options().stream().map(OptionSpec::longestName)
                .filter(name -> !name.equals("--help") && !name.equals("--version"))
                .filter(name -> !reference.contains("`" + name)).toList();
    }

    @Test
    void renderOptions_areInTheReference() throws IOException {
        assertEquals(List.of(), undocumented(new RenderCommand(System.out, System.err, null)));
    }

    @Test
    void infoOptions_areInTheReference() throws IOException {
        assertEquals(List.of(), undocumented(new InfoCommand(System.out, System.err)));
    }
}
