package raytracer.app;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import raytracer.bench.Bench;

/** {@code bench ...}: the benchmark, {@code raytracer.bench.Bench}, with its options listed for --help. */
@Command(name = "bench", versionProvider = Cli.Version.class, mixinStandardHelpOptions = true,
        description = "Runs the benchmark: render time against error for every configuration, kernel accuracy, "
                + "OBJ reading and whole command-line renders; writes results.md, results.csv and time-vs-error.png.")
final class BenchCommand implements Callable<Integer> {

    @Option(names = "--quick", description = "160x120, fewer configurations, ground truths made on the fly; "
            + "its times are indicative only")
    boolean quick;
    @Option(names = "--out", paramLabel = "DIR", description = "where the results go (default: bench-results/<time>)")
    Path out;
    @Option(names = "--scene", paramLabel = "NAME", description = "course, bigmesh, far or horizon: the scenes of the"
            + " render tables; repeat for several (default: all). The kernel, OBJ-reading and whole command-line"
            + " measurements always run")
    List<String> scenes = new ArrayList<>();
    @Option(names = "--regenerate-references", description = "only render the stored ground truths (reference/bench)"
            + " again: the --scene ones, or all")
    boolean regenerate;

    @Override
    public Integer call() throws Exception {
        final List<String> args = new ArrayList<>();
        if (quick)
            args.add("--quick");
        if (regenerate)
            args.add("--regenerate-references");
        if (out != null)
            args.addAll(List.of("--out", out.toString()));
        for (final String scene : scenes)
            args.addAll(List.of("--scene", scene));
        return Bench.run(args.toArray(new String[0]));
    }
}
