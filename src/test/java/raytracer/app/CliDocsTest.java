package raytracer.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

/**
 * docs/cli.md names every option each command has, and no other: its synopsis, a line or more per
 * command, and its table, a row per option of render. Help and version, which every command takes,
 * the page says once.
 */
@Tag("project")
class CliDocsTest {

    private static final Path PAGE = Path.of("docs", "cli.md");
    /** An option's name: a dash or two, then a letter. */
    private static final Pattern OPTION = Pattern.compile("(?<![\\w-])(--?[A-Za-z][\\w-]*)");
    private static List<String> page;

    @BeforeAll
    static void read() throws IOException {
        page = Files.readAllLines(PAGE);
    }

    /** The names of a command's options, help and version aside. */
    private static Set<String> options(final String command) {
        final CommandLine cli = Cli.commandLine(new PrintStream(new ByteArrayOutputStream()),
                new PrintStream(new ByteArrayOutputStream()), null);
        final Set<String> names = new TreeSet<>();
        for (final OptionSpec o : cli.getSubcommands().get(command).getCommandSpec().options())
            if (!o.usageHelp() && !o.versionHelp()) {
                names.addAll(List.of(o.names()));
                // picocli's negated form of a yes-or-no option: --smooth and --no-smooth.
                if (o.negatable())
                    for (final String name : o.names())
                        if (name.startsWith("--"))
                            names.add(name.startsWith("--no-") ? "--" + name.substring(5) : "--no-" + name.substring(2));
            }
        return names;
    }

    private static Set<String> named(final String text) {
        final Set<String> names = new TreeSet<>();
        final Matcher m = OPTION.matcher(text);
        while (m.find())
            names.add(m.group(1));
        return names;
    }

    /** The lines of the "## Options" section up to the next section. */
    private static List<String> optionsSection() {
        final int from = page.indexOf("## Options");
        assertTrue(from >= 0, PAGE + " has no '## Options' section");
        int to = from + 1;
        while (to < page.size() && !page.get(to).startsWith("## "))
            to++;
        return page.subList(from + 1, to);
    }

    /** Per command, the options its synopsis lines name (the first code block of the section). */
    private static Map<String, Set<String>> synopsis() {
        final List<String> section = optionsSection();
        final int open = section.indexOf("```"), close = section.subList(open + 1, section.size()).indexOf("```") + open + 1;
        final Map<String, Set<String>> byCommand = new LinkedHashMap<>();
        String command = null;
        for (final String line : section.subList(open + 1, close)) {
            String rest = line;
            if (line.startsWith("java -jar ")) {
                final String[] words = line.split("\\s+");
                command = words[3].equals("[render]") ? "render" : words[3];
                rest = line.substring(line.indexOf(words[3]) + words[3].length());
            }
            byCommand.computeIfAbsent(command, k -> new TreeSet<>()).addAll(named(rest));
        }
        return byCommand;
    }

    @Test
    void synopsis_everyCommand_namesExactlyItsOptions() {
        final Map<String, Set<String>> synopsis = synopsis();

        assertEquals(Set.of("render", "info", "check", "bench"), synopsis.keySet(), "the commands of the synopsis");
        for (final String command : synopsis.keySet())
            assertEquals(options(command), synopsis.get(command), "the options of " + command + " in " + PAGE + "'s synopsis");
    }

    @Test
    void table_everyOptionOfRender_hasARowAndNoOtherHasOne() {
        final Set<String> rows = new TreeSet<>();
        for (final String line : optionsSection())
            if (line.startsWith("| `"))
                rows.addAll(named(line.substring(0, line.indexOf('|', 1))));

        assertEquals(options("render"), rows, "the options with a row in " + PAGE + "'s table");
    }
}
