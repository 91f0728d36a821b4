package raytracer.app;

import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import raytracer.bench.Bench;
import raytracer.bench.BenchOptions;

/** {@code bench ...}: the benchmark, {@link Bench}, its options parsed here once. */
@Command(name = "bench", versionProvider = Cli.Version.class, mixinStandardHelpOptions = true,
        description = BenchOptions.DESCRIPTION)
final class BenchCommand implements Callable<Integer> {

    @Mixin
    BenchOptions options;

    @Override
    public Integer call() throws Exception {
        return Bench.run(options);
    }
}
