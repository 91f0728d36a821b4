package raytracer.app;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Unmatched;
import raytracer.bench.Bench;

/** {@code bench ...}: the benchmark, with the options of {@code raytracer.bench.Bench}. */
@Command(name = "bench", versionProvider = Cli.Version.class, mixinStandardHelpOptions = true,
        description = "Runs the benchmark: bench [--quick] [--out DIR] [--scene NAME]... [--regenerate-references]")
final class BenchCommand implements Callable<Integer> {

    @Unmatched
    List<String> args = new ArrayList<>();

    @Override
    public Integer call() throws Exception {
        return Bench.run(args.toArray(new String[0]));
    }
}
