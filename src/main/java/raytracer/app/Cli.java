package raytracer.app;

import java.io.PrintStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.util.Set;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.IVersionProvider;

/**
 * The command line: {@code render} (the default when no subcommand is named), {@code bench} and
 * {@code info}, each with --help and --version. Exit codes: 0 done, 1 rendering failed, 2 bad
 * command line or input; errors are one line on standard error.
 */
@Command(name = "raytracer", mixinStandardHelpOptions = true, versionProvider = Cli.Version.class,
        description = "The Prog2 course ray tracer.", subcommands = { RenderCommand.class, BenchCommand.class,
                InfoCommand.class, CommandLine.HelpCommand.class })
public final class Cli {

    private static final Set<String> FIRST_WORDS = Set.of("render", "bench", "info", "-h", "--help", "-V", "--version",
            "help");

    /** The version, from the jar's manifest when there is one. */
    static final class Version implements IVersionProvider {
        @Override
        public String[] getVersion() {
            final String v = Cli.class.getPackage().getImplementationVersion();
            return new String[] { "raytracer " + (v == null ? "(development build)" : v) };
        }
    }

    private Cli() {
    }

    public static int run(final String[] args, final PrintStream out, final PrintStream err) {
        final String[] full = args.length > 0 && FIRST_WORDS.contains(args[0]) ? args : prepend("render", args);
        final CommandLine cli = new CommandLine(new Cli(), new CommandLine.IFactory() {
            @Override
            public <K> K create(final Class<K> type) throws Exception {
                if (type == RenderCommand.class)
                    return type.cast(new RenderCommand(out, err));
                if (type == InfoCommand.class)
                    return type.cast(new InfoCommand(out));
                return CommandLine.defaultFactory().create(type);
            }
        });
        cli.setOut(new PrintWriter(out, true, StandardCharsets.UTF_8));
        cli.setErr(new PrintWriter(err, true, StandardCharsets.UTF_8));
        cli.setParameterExceptionHandler((e, arguments) -> {
            err.println("raytracer: " + e.getMessage().strip() + " (see --help)");
            return RenderCommand.USAGE;
        });
        cli.setExecutionExceptionHandler((e, command, parsed) -> {
            if (e instanceof UsageException || e instanceof IllegalArgumentException) {
                err.println("raytracer: " + e.getMessage());
                return RenderCommand.USAGE;
            }
            err.println("raytracer: failed: " + e);
            return RenderCommand.FAILED;
        });
        return cli.execute(full);
    }

    private static String[] prepend(final String first, final String[] rest) {
        final String[] all = new String[rest.length + 1];
        all[0] = first;
        System.arraycopy(rest, 0, all, 1, rest.length);
        return all;
    }
}
