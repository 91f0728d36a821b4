package raytracer.check.course;

import java.nio.file.Path;

import raytracer.provenance.Blame;
import raytracer.sandbox.Confinement;
import raytracer.sandbox.MissingClassException;

/**
 * One check, as the sandbox JVM runs it: in a class loader of its own, holding the submission's
 * classes and a fresh copy of everything else, so that nothing one check leaves behind (a static list,
 * a thread) is seen by the next.
 *
 * <p>Arguments: {@code --model FILE --work DIR --large-obj FILE --size WxH}.
 */
public final class CheckProcess {

    private CheckProcess() {
    }

    /** The sandbox's entry: the named check's verdict, as {@link Protocol#encode}; never an exception. */
    public static String run(final String name, final String[] args) {
        try {
            return Protocol.encode(verdict(Catalog.byName().get(name), name, setup(args)));
        } catch (final Throwable t) {
            return Protocol.encode(failure(t));
        }
    }

    private static Setup setup(final String[] args) {
        Path model = null, work = null, largeObj = null;
        int width = 0, height = 0;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--model" -> model = Path.of(args[++i]);
                case "--work" -> work = Path.of(args[++i]);
                case "--large-obj" -> largeObj = Path.of(args[++i]);
                case "--size" -> {
                    final String[] wh = args[++i].split("x");
                    width = Integer.parseInt(wh[0]);
                    height = Integer.parseInt(wh[1]);
                }
                default -> throw new IllegalArgumentException("unknown argument " + args[i]);
            }
        }
        return new Setup(model, work, largeObj, width, height);
    }

    private static Verdict verdict(final Check check, final String name, final Setup setup) {
        if (check == null)
            return new Verdict(Status.ERROR, "no check is named " + name, Double.NaN);
        try {
            return check.body().run(setup);
        } catch (final Throwable t) {
            return failure(t);
        }
    }

    /** What a throwable that ended a check says of the submission: a class it lacks, a refusal, or where it broke. */
    private static Verdict failure(final Throwable t) {
        final String missing = MissingClassException.sentence(t);
        if (missing != null)
            return Verdict.fail(missing).with("missing", 1);
        final Throwable refused = Confinement.refusalIn(t);
        if (refused != null) {
            final String at = Blame.at(refused);
            return new Verdict(Status.ERROR, Confinement.describe(refused) + (at == null ? "" : " (at " + at + ")"),
                    Double.NaN);
        }
        return new Verdict(Status.ERROR, "exception: " + Blame.describe(t), Double.NaN);
    }
}
