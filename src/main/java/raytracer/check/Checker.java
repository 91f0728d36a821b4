package raytracer.check;

import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;

import raytracer.check.course.Catalog;
import raytracer.check.course.Check.Need;
import raytracer.check.course.Check;
import raytracer.check.course.Status;
import raytracer.check.course.Verdict;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.course.MainScene;
import raytracer.image.ImageDiff;
import raytracer.image.Png;
import raytracer.mesh.ObjSyntaxException;
import raytracer.render.TileRenderer;
import raytracer.scene.CourseScene;

/**
 * Grades an implementation of the course API: runs the checks of {@link Catalog} in a child JVM
 * holding the implementation, compares its picture of the course scene with a reference and its
 * times with the project's own, measured the same way in a second child JVM.
 */
public final class Checker {

    /** A picture passes when at most this share of its pixels is off by more than PIXEL_LEVELS. */
    public static final double PIXEL_SHARE = 0.001;
    public static final int PIXEL_LEVELS = 8;
    /** A time fails when it is more than this many times the project's. */
    public static final double SLOWER = 10;
    /** Times below this are noise; ratios are taken against it at least. */
    private static final double NOISE_SECONDS = 0.02;

    /**
     * What to check: the implementation (a class directory or jar; null for the project itself), the
     * model and picture of the fidelity check (null for the bundled ones; a model without a picture is
     * compared with the project's own render of it), each check's time limit, a limit for all checks
     * together (infinite: none), and a directory to keep the pictures in (null: none).
     */
    public record Options(Path impl, Path model, Path reference, double timeoutSeconds, double totalSeconds,
            Path pictures) {
    }

    /** The pictures that --out keeps: the implementation's, the expected one, and where they differ. */
    public static final String YOURS = "yours.png", EXPECTED = "expected.png", DIFFERENCE = "difference.png";

    private Checker() {
    }

    /** Every check. */
    public static List<Result> run(final Options options) throws IOException, InterruptedException {
        return run(options, Catalog.all().stream().map(Check::name).toList());
    }

    /**
     * The named checks, in the catalog's order.
     *
     * @throws IllegalArgumentException if the reference picture is no picture
     */
    public static List<Result> run(final Options options, final Collection<String> names)
            throws IOException, InterruptedException {
        final List<Check> chosen = Catalog.all().stream().filter(c -> names.contains(c.name())).toList();
        final Path work = Files.createTempDirectory("raytracer-check-");
        try {
            return run(options, chosen, work);
        } finally {
            try (Stream<Path> files = Files.walk(work)) {
                files.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            }
        }
    }

    private static List<Result> run(final Options options, final List<Check> chosen, final Path work)
            throws IOException, InterruptedException {
        final Path model = options.model() != null ? options.model() : Bundled.find(Bundled.MODEL, work);
        final Path reference = options.reference() != null ? options.reference()
                : options.model() == null ? Bundled.find(Bundled.PICTURE, work) : null;
        final Map<String, String> skipped = new HashMap<>();
        final List<String> args = new ArrayList<>(List.of("--work", work.toAbsolutePath().toString()));
        if (model != null)
            args.addAll(List.of("--model", model.toAbsolutePath().toString()));
        int[] picture = null;
        final int[] size = new int[2];
        String noPicture = null;
        if (reference == null && options.model() != null && chosen.stream().anyMatch(c -> c.needs(Need.EXPECTED_PICTURE))) {
            size[0] = CourseScene.WIDTH;
            size[1] = CourseScene.HEIGHT;
            try {
                picture = ownPicture(options.model(), size[0], size[1]);
            } catch (final ObjSyntaxException e) {
                // The implementation's reader may take it; there is just nothing to compare its picture with.
                noPicture = "no expected picture: the project's reader rejects " + e.getMessage() + " (give --reference)";
            }
            args.addAll(List.of("--size", size[0] + "x" + size[1]));
        } else if (reference != null) {
            try {
                picture = Png.read(reference, size);
            } catch (final IOException e) {
                throw new IllegalArgumentException("cannot read the reference picture '" + reference + "': "
                        + e.getMessage(), e);
            }
            args.addAll(List.of("--size", size[0] + "x" + size[1]));
        }
        if (picture == null && noPicture == null)
            noPicture = "no picture: " + Bundled.PICTURE + " is neither in the jar nor here";
        for (final Check c : chosen)
            if (c.needs(Need.MODEL) && model == null)
                skipped.put(c.name(), "no model: " + Bundled.MODEL + " is neither in the jar nor here");
            else if (c.needs(Need.EXPECTED_PICTURE) && picture == null)
                skipped.put(c.name(), noPicture);
        if (chosen.stream().anyMatch(c -> c.needs(Need.LARGE_OBJ))) {
            final Path large = work.resolve("large-200k.obj");
            LargeObj.write(large);
            args.addAll(List.of("--large-obj", large.toAbsolutePath().toString()));
        }

        final List<String> first = new ArrayList<>(), timed = new ArrayList<>();
        for (final Check c : chosen)
            if (!skipped.containsKey(c.name()))
                (c.needs(Need.TIMED) ? timed : first).add(c.name());
        final long deadline = Double.isInfinite(options.totalSeconds()) ? Long.MAX_VALUE
                : System.nanoTime() + (long) (options.totalSeconds() * 1e9);
        final ChildJvm impl = new ChildJvm(options.impl(), options.timeoutSeconds(), args, work.resolve("impl-cwd"),
                deadline);
        final Map<String, Verdict> got = new HashMap<>(impl.run(first));
        // A fresh JVM for the times, as the project's own get: neither is warmed by the other checks.
        got.putAll(impl.run(timed));
        final Map<String, Verdict> own = options.impl() == null ? null
                : new ChildJvm(null, options.timeoutSeconds(), args, work.resolve("project-cwd"), Long.MAX_VALUE).run(timed);

        final List<Result> results = new ArrayList<>();
        for (final Check c : chosen) {
            final String name = c.name();
            Verdict v = skipped.containsKey(name) ? Verdict.skip(skipped.get(name)) : got.get(name);
            if (c.needs(Need.EXPECTED_PICTURE) && v.status() == Status.PASS) {
                v = compare(Catalog.picture(work), picture);
                if (options.pictures() != null)
                    keep(Catalog.picture(work), picture, size, options.pictures());
            }
            else if (c.needs(Need.TIMED) && !skipped.containsKey(name))
                v = beside(v, own == null ? null : own.get(name));
            results.add(new Result(c.section(), name, c.basis(), v.status(), v.figure(), impl.seconds(name), v.numbers()));
        }
        return results;
    }

    /**
     * The project's own picture of the course scene with the model: the same scene, made here by the
     * project's classes, rendered by its engine (which gives the course path's pixels).
     */
    private static int[] ownPicture(final Path model, final int width, final int height) throws IOException {
        final Scene scene;
        try {
            scene = MainScene.build(model.toString(), width, height);
        } catch (final FileNotFoundException e) {
            throw new IllegalArgumentException("cannot read the model '" + model + "': " + e.getMessage(), e);
        }
        return TileRenderer.render(new Renderer(scene, width, height, CourseScene.SUPERSAMPLE), width, height,
                Runtime.getRuntime().availableProcessors());
    }

    /** Writes the implementation's picture, the expected one and a map of their differences into dir. */
    private static void keep(final Path rendered, final int[] expected, final int[] size, final Path dir)
            throws IOException {
        Files.createDirectories(dir);
        Files.copy(rendered, dir.resolve(YOURS), StandardCopyOption.REPLACE_EXISTING);
        Png.writeAtomically(expected, size[0], size[1], dir.resolve(EXPECTED));
        Png.writeAtomically(DifferenceMap.of(Png.read(rendered, new int[2]), expected), size[0], size[1],
                dir.resolve(DIFFERENCE));
    }

    /** The rendered picture against the reference. */
    private static Verdict compare(final Path rendered, final int[] reference) {
        final int[] size = new int[2];
        final int[] pixels;
        try {
            pixels = Png.read(rendered, size);
        } catch (final IOException e) {
            throw new UncheckedIOException(e);
        }
        final ImageDiff diff = ImageDiff.of(pixels, reference);
        final long off = Math.round(diff.fractionOver(PIXEL_LEVELS) * pixels.length);
        final String figure = count(off) + " of " + count(pixels.length) + " pixels off by more than " + PIXEL_LEVELS
                + " levels" + (off == 0 ? "" : String.format(Locale.ROOT, " (%.3f %%)", 100.0 * off / pixels.length))
                + ", largest difference " + diff.maxError();
        final boolean passed = off <= PIXEL_SHARE * pixels.length;
        return Verdict.of(passed, passed ? figure : figure + String.format(Locale.ROOT, " (limit %.1f %%)", 100 * PIXEL_SHARE))
                .with("pixelsOff", off).with("pixels", pixels.length).with("largestDifference", diff.maxError());
    }

    /** A measured time beside the project's own: fails when it is more than {@link #SLOWER} times as long. */
    private static Verdict beside(final Verdict measured, final Verdict own) {
        final String ownFigure = own == null ? "the project itself"
                : own.status() == Status.PASS ? "project " + own.figure() : "project: " + own.figure();
        if (measured.status() != Status.PASS || own == null || own.status() != Status.PASS)
            return measured.withFigure(measured.figure() + " (" + ownFigure + ")");
        final double ratio = measured.seconds() / Math.max(own.seconds(), NOISE_SECONDS);
        final String figure = measured.figure() + ", " + ownFigure + String.format(Locale.ROOT, " (%.1f×)", ratio);
        final Verdict v = ratio > SLOWER ? Verdict.fail(figure + String.format(Locale.ROOT, ", limit %.0f×", SLOWER))
                : Verdict.pass(figure);
        return v.with("seconds", measured.seconds()).with("projectSeconds", own.seconds()).with("ratio", ratio);
    }

    static String count(final long n) {
        return String.format(Locale.ROOT, "%,d", n);
    }
}
