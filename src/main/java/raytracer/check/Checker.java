package raytracer.check;

import java.awt.image.BufferedImage;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Collection;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import raytracer.check.course.Catalog;
import raytracer.check.course.LargeGrid;
import raytracer.check.course.Check.Need;
import raytracer.check.course.Check;
import raytracer.check.course.Status;
import raytracer.check.course.Verdict;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.course.MainScene;
import raytracer.image.ImageDiff;
import raytracer.image.Png;
import raytracer.obj.ObjSyntaxException;
import raytracer.render.TileRenderer;
import raytracer.sandbox.Scratch;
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
    /** Pixels off by more than PIXEL_LEVELS up to this many are listed in the figure, where they are and by how much. */
    static final int LISTED = 20;
    /** A time fails when it is more than this many times the project's. */
    public static final double SLOWER = 10;

    /**
     * What to check: the submission (null for the project itself), the model and picture of the fidelity
     * check (null for the bundled ones; a model without a picture is compared with the project's own
     * render of it), each check's time limit, a limit for all checks together (infinite: none), a
     * directory to keep the pictures in (null: none), and whether the submission's code is confined
     * (a security manager; false only where this Java has none and the user asked to go on without).
     */
    public record Options(Submission submission, Path model, Path reference, double timeoutSeconds,
            double totalSeconds, Path pictures, boolean confined) {
    }

    /**
     * The results, in the catalog's order, the lines the submission printed that imitated the check's
     * own, and the course scene's pictures kept (none when they were not asked for).
     */
    public record Graded(List<Result> results, List<String> forged, Pictures pictures) {
    }

    /**
     * The course scene's pictures kept in a folder: the files written, in the order a reader looks at
     * them, and why one that is not there is missing ("" when all are).
     */
    public record Pictures(Path dir, List<String> written, String missing) {

        public static final Pictures NONE = new Pictures(null, List.of(), "");
    }

    /** The pictures that --out keeps: the implementation's, the expected one, where they differ, and the worst places enlarged. */
    public static final String YOURS = "yours.png", EXPECTED = "expected.png", DIFFERENCE = "difference.png",
            CROPS = "difference-worst.png";

    private Checker() {
    }


    /**
     * The named checks, in the catalog's order.
     *
     * @throws IllegalArgumentException if the reference picture is no picture
     */
    public static Graded run(final Options options, final Collection<String> names)
            throws IOException, InterruptedException {
        final List<Check> chosen = Catalog.all().stream().filter(c -> names.contains(c.name())).toList();
        final Path work = Scratch.folder("raytracer-check");
        try {
            return run(options, chosen, work);
        } finally {
            Scratch.deleteQuietly(work);
        }
    }

    private static Graded run(final Options options, final List<Check> chosen, final Path work)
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
            LargeGrid.write(large);
            args.addAll(List.of("--large-obj", large.toAbsolutePath().toString()));
        }

        final List<String> first = new ArrayList<>(), timed = new ArrayList<>();
        for (final Check c : chosen)
            if (!skipped.containsKey(c.name()))
                (c.needs(Need.TIMED) ? timed : first).add(c.name());
        final long deadline = Double.isInfinite(options.totalSeconds()) ? Long.MAX_VALUE
                : System.nanoTime() + (long) (options.totalSeconds() * 1e9);
        final Submission submission = options.submission();
        final List<Path> readable = new ArrayList<>(List.of(work));
        if (model != null)
            readable.add(model);
        final ChildJvm impl = new ChildJvm(new ChildJvm.Target(submission == null ? null : submission.classes(),
                submission == null ? Map.of() : submission.notCompiled(), readable, options.confined()),
                options.timeoutSeconds(), args, work.resolve("impl-cwd"), deadline);
        final Map<String, Verdict> got = new HashMap<>(impl.run(first));
        final List<String> forged = new ArrayList<>(impl.forged());
        if (submission == null)
            got.putAll(impl.run(timed));
        else if (!timed.isEmpty()) {
            final SpeedComparison speed = new SpeedComparison(impl.target(),
                    new ChildJvm.Target(null, Map.of(), readable, options.confined()), args, work,
                    options.timeoutSeconds(), deadline);
            got.putAll(speed.run(timed));
            forged.addAll(speed.forged());
        }

        final List<Result> results = new ArrayList<>();
        Pictures kept = Pictures.NONE;
        for (final Check c : chosen) {
            final String name = c.name();
            Verdict v = skipped.containsKey(name) ? Verdict.skip(skipped.get(name)) : got.get(name);
            if (c.needs(Need.EXPECTED_PICTURE)) {
                final Path rendered = v.status() == Status.PASS ? Catalog.picture(work) : null;
                if (rendered != null)
                    v = compare(rendered, picture, size[0]);
                if (options.pictures() != null)
                    kept = keep(rendered, picture, size, options.pictures(), v);
            } else if (c.needs(Need.TIMED) && submission == null && !skipped.containsKey(name))
                v = v.withFigure(v.figure() + " (the project itself)");
            results.add(new Result(c.section(), name, c.basis(), v.status(), v.figure(), impl.seconds(name), v.numbers()));
        }
        return new Graded(results, forged, kept);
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

    /**
     * Writes what there is of the course scene's pictures into dir: the expected one whenever there is
     * one, the submission's when it rendered, and where the two differ when both are there.
     */
    private static Pictures keep(final Path rendered, final int[] expected, final int[] size, final Path dir,
            final Verdict verdict) throws IOException {
        Files.createDirectories(dir);
        final List<String> written = new ArrayList<>();
        final List<String> missing = new ArrayList<>();
        int[] yours = null;
        if (rendered != null)
            try {
                yours = Png.read(rendered, new int[2]);
                Files.copy(rendered, dir.resolve(YOURS), StandardCopyOption.REPLACE_EXISTING);
                written.add(YOURS);
            } catch (final IOException e) {
                missing.add(YOURS + ": the picture the check rendered could not be read (" + e.getMessage() + ")");
            }
        else
            missing.add(YOURS + ": the course scene was not rendered (" + CheckReport.word(verdict.status()) + ": "
                    + verdict.figure() + ")");
        if (expected != null) {
            Png.writeAtomically(expected, size[0], size[1], dir.resolve(EXPECTED));
            written.add(EXPECTED);
        } else
            missing.add(EXPECTED + ": " + verdict.figure());
        if (yours != null && expected != null && yours.length == expected.length) {
            Png.writeAtomically(DifferenceMap.of(yours, expected, size[0], size[1]), dir.resolve(DIFFERENCE));
            written.add(DIFFERENCE);
            final BufferedImage crops = DifferenceMap.crops(yours, expected, size[0], size[1]);
            if (crops != null) {
                Png.writeAtomically(crops, dir.resolve(CROPS));
                written.add(CROPS);
            }
        }
        return new Pictures(dir, written, String.join("; ", missing));
    }

    /** The rendered picture against the reference. */
    private static Verdict compare(final Path rendered, final int[] reference, final int width) {
        final int[] size = new int[2];
        final int[] pixels;
        try {
            pixels = Png.read(rendered, size);
        } catch (final IOException e) {
            return new Verdict(Status.ERROR, "the course scene's picture was not written where the check leaves it ("
                    + e.getMessage() + ")", Double.NaN);
        }
        if (pixels.length != reference.length)
            return new Verdict(Status.ERROR, "the course scene's picture is " + size[0] + "x" + size[1]
                    + ", not the reference's size", Double.NaN);
        final ImageDiff diff = ImageDiff.of(pixels, reference);
        final long off = Math.round(diff.fractionOver(PIXEL_LEVELS) * pixels.length);
        final List<DifferenceMap.Pixel> worst = DifferenceMap.worst(pixels, reference, width, LISTED + 1);
        final String figure = count(off) + " of " + count(pixels.length) + " pixels off by more than " + PIXEL_LEVELS
                + " levels" + (off == 0 ? "" : String.format(Locale.ROOT, " (%.3f %%)", 100.0 * off / pixels.length))
                + ", largest difference " + diff.maxError()
                + (off > 0 && off <= LISTED ? ": at " + String.join(", ", worst.stream().map(Object::toString).toList())
                        : "");
        final boolean passed = off <= PIXEL_SHARE * pixels.length;
        return Verdict.of(passed, passed ? figure : figure + String.format(Locale.ROOT, " (limit %.1f %%)", 100 * PIXEL_SHARE))
                .with("pixelsOff", off).with("pixels", pixels.length).with("largestDifference", diff.maxError());
    }

    static String count(final long n) {
        return String.format(Locale.ROOT, "%,d", n);
    }
}
