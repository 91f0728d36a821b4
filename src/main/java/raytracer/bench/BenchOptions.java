package raytracer.bench;

import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Set;

import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.Option;
import picocli.CommandLine.TypeConversionException;

/**
 * The benchmark's options, parsed once by picocli, for the command line's {@code bench} and for
 * {@link Bench#main} alike.
 */
public final class BenchOptions {

    /** What the benchmark does, for both commands' help. */
    public static final String DESCRIPTION = "Runs the benchmark: render time against error for every configuration,"
            + " kernel accuracy, OBJ reading and whole command-line renders; writes results.md, results.csv and"
            + " time-vs-error.png.";

    @Option(names = "--quick", description = "160x120, fewer configurations, ground truths made on the fly; "
            + "its times are indicative only")
    boolean quick;
    @Option(names = "--out", paramLabel = "DIR", description = "where the results go (default: bench-results/<time>)")
    Path out;
    @Option(names = "--scene", paramLabel = "NAME", converter = SceneName.class, description = "course, bigmesh,"
            + " far or horizon: the scenes of the render tables; repeat for several (default: all). The kernel,"
            + " OBJ-reading and whole command-line measurements always run")
    List<BenchScene> scenes = new ArrayList<>();
    @Option(names = "--regenerate-references", description = "only render the stored ground truths (reference/bench)"
            + " again: the --scene ones, or all")
    boolean regenerate;

    /** A scene by the name the tables use. */
    static final class SceneName implements ITypeConverter<BenchScene> {
        @Override
        public BenchScene convert(final String value) {
            try {
                return BenchScene.byId(value);
            } catch (final IllegalArgumentException e) {
                throw new TypeConversionException(e.getMessage());
            }
        }
    }

    /** The scenes asked for, or all. */
    Set<BenchScene> scenes() {
        return scenes.isEmpty() ? EnumSet.allOf(BenchScene.class) : EnumSet.copyOf(scenes);
    }

    /** Where the results go: the folder asked for, or a new one named by the time. */
    Path out() {
        return out != null ? out
                : Path.of("bench-results", LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss")));
    }
}
