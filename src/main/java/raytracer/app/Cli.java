package raytracer.app;

import java.io.PrintStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Set;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.IVersionProvider;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import raytracer.provenance.Blame;
import raytracer.provenance.Release;

/**
 * The command line: {@code render} (the default when no subcommand is named), {@code bench},
 * {@code info} and {@code check}, each with --help and --version. Exit codes: 0 done, 1 rendering failed, 2 bad
 * command line or input; errors are one line on standard error.
 */
@Command(name = "raytracer", mixinStandardHelpOptions = true, versionProvider = Cli.Version.class,
        description = { "The Prog2 course ray tracer.",
                "Without a subcommand it renders: raytracer [SCENE] [options], the options of 'render --help'." },
        subcommands = { RenderCommand.class, InfoCommand.class, BenchCommand.class, CheckCommand.class,
                CommandLine.HelpCommand.class })
public final class Cli {

    /** Words that are the top-level command's own when they come first. */
    private static final Set<String> OWN_OPTIONS = Set.of("-h", "--help", "-V", "--version");

    /** The version, from the jar's manifest when there is one. */
    static final class Version implements IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] { Release.version() };
        }
    }

    private Cli() {
    }

    public static int run(final String[] args, final PrintStream out, final PrintStream err) {
        return run(args, out, err, null);
    }

    /**
     * Runs the command line as its process's own work (Main): a render may then also set the JIT's
     * policy for the process ({@link ShortRunJit}).
     */
    public static int runAsProcess(final String[] args) {
        return run(args, System.out, System.err, ShortRunJit.startFor(args));
    }

    /** The subcommands' names, render first, read from this class's annotation without building the command line. */
    static List<String> subcommandNames() {
        return Arrays.stream(Cli.class.getAnnotation(Command.class).subcommands())
                .map(c -> c.getAnnotation(Command.class).name()).toList();
    }

    /** Whether the arguments name no subcommand but render, nor ask for help or the version. */
    static boolean rendersOnly(final String[] args) {
        final List<String> subcommands = subcommandNames();
        for (final String a : args)
            if (OWN_OPTIONS.contains(a) || !a.equals("render") && subcommands.contains(a))
                return false;
        return true;
    }

    private static int run(final String[] args, final PrintStream out, final PrintStream err, final ShortRunJit jit) {
        final CommandLine cli = commandLine(out, err, jit);
        return cli.execute(subcommandFirst(cli, args));
    }

    /** The command line and its subcommands, printing to out and err, with their handlers of errors. */
    static CommandLine commandLine(final PrintStream out, final PrintStream err, final ShortRunJit jit) {
        final CommandLine cli = new CommandLine(new Cli(), new CommandLine.IFactory() {
            @Override
            public <K> K create(final Class<K> type) throws Exception {
                if (type == RenderCommand.class)
                    return type.cast(new RenderCommand(out, err, jit));
                if (type == InfoCommand.class)
                    return type.cast(new InfoCommand(out, err));
                if (type == CheckCommand.class)
                    return type.cast(new CheckCommand(out));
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
            // An IllegalArgumentException of the user's own classes is a failure of theirs, named where it was thrown.
            if (e instanceof UsageException || e instanceof IllegalArgumentException && !Blame.inForeignCode(e)) {
                err.println("raytracer: " + e.getMessage());
                return RenderCommand.USAGE;
            }
            err.println("raytracer: failed: " + Blame.describe(e));
            return RenderCommand.FAILED;
        });
        return cli;
    }

    /**
     * The arguments with the subcommand first: where one is named after some render options
     * ({@code --quiet render x.yaml}) it is moved to the front; where none is named, render is.
     */
    private static String[] subcommandFirst(final CommandLine cli, final String[] args) {
        if (args.length > 0 && OWN_OPTIONS.contains(args[0]))
            return args;
        // help --version: the version, as --version gives it.
        if (args.length == 2 && args[0].equals("help") && (args[1].equals("--version") || args[1].equals("-V")))
            return new String[] { args[1] };
        final Map<String, CommandLine> subcommands = cli.getSubcommands();
        final CommandSpec render = subcommands.get("render").getCommandSpec();
        for (int i = 0; i < args.length; i++) {
            final String a = args[i];
            if (subcommands.containsKey(a)) {
                final String[] moved = new String[args.length];
                moved[0] = a;
                System.arraycopy(args, 0, moved, 1, i);
                System.arraycopy(args, i + 1, moved, i + 1, args.length - i - 1);
                return moved;
            }
            if (!a.startsWith("-") || a.equals("--"))
                break;
            final OptionSpec option = a.contains("=") ? null : render.findOption(a);
            if (option != null && option.arity().max() > 0)
                i++;
        }
        return prepend("render", args);
    }

    private static String[] prepend(final String first, final String[] rest) {
        final String[] all = new String[rest.length + 1];
        all[0] = first;
        System.arraycopy(rest, 0, all, 1, rest.length);
        return all;
    }
}
