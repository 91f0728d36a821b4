package raytracer.app;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import raytracer.compile.CompiledScene;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.mesh.Orientation;
import raytracer.pixels.Sampling;
import raytracer.pixels.StopRule;
import raytracer.render.RenderException;
import raytracer.render.RenderLimits;
import raytracer.render.TileRenderer;
import raytracer.sampling.SamplePattern;
import raytracer.scene.CourseScene;
import raytracer.scene.file.SceneFile;

/** {@code render [SCENE]}: renders a scene file, or the course scene, to an image file. */
@Command(name = "render", mixinStandardHelpOptions = true, versionProvider = Cli.Version.class,
        description = "Renders SCENE (a YAML scene file; default: the course's scene) to an image.")
public final class RenderCommand implements Callable<Integer> {

    public static final int OK = 0, FAILED = 1, USAGE = 2;


    @Parameters(arity = "0..1", paramLabel = "SCENE", description = "a YAML scene file (docs/scenes.md)")
    Path sceneFile;
    @Option(names = "--model", paramLabel = "FILE",
            description = "OBJ model in the bunny's place (in a scene file: the mesh marked model: true)")
    Path model;
    @Option(names = "--fit", description = "scale and move the model so that its box has the bunny's centre and "
            + "largest side (without: scale 25 and (-3, 0, 0), as the course places the bunny)")
    boolean fit;
    @Option(names = "--up", paramLabel = "AXIS", description = "the model's up axis, x, y, z, -x, -y or -z, turned to"
            + " the scene's (y) before --rotate and --fit; 'info MODEL.obj' guesses it (default: y)")
    String up;
    @Option(names = "--rotate", paramLabel = "X,Y,Z", description = "turn the model by X, then Y, then Z degrees about"
            + " the axes, after --up and before --fit (180 about y: it faces the other way)")
    String rotate;
    /** The model's turn that --up and --rotate ask for, row by row; null for none. */
    private double[] turn;
    @Option(names = { "-o", "--output" }, paramLabel = "FILE", description = "image to write, .png or .pfm, or - for standard output (default: render.png)")
    Path outputFile = Path.of("render.png");
    @Option(names = "--format", paramLabel = "F",
            description = "png (8-bit) or pfm (linear float); default: what the output's name says")
    String format;
    /** Where and how the picture is written, decided by {@link #check}. */
    private ImageOutput output;
    @Option(names = "--width", paramLabel = "N", description = "image width (default: 640, or the scene's)")
    Integer width;
    @Option(names = "--height", paramLabel = "N", description = "image height (default: 480, or the scene's)")
    Integer height;
    @Option(names = { "-s", "--supersample" }, paramLabel = "N",
            description = "N x N samples per pixel, the most an adaptive pixel takes (default: 2, or the scene's)")
    Integer superSample;
    // RenderCommandTest holds this help to naming every SamplePattern.
    @Option(names = "--sampler", paramLabel = "NAME", description = "where a pixel's samples go: course (the course's"
            + " grid), jitter (one random sample per cell) or sobol (scrambled Sobol points); default: course, or the"
            + " scene's")
    String sampler;
    @Option(names = "--seed", paramLabel = "N", description = "0 to " + RenderLimits.MAX_SEED
            + ": where the jitter and sobol samplers put their samples (default: 1, or the scene's)")
    Long seed;
    @Option(names = "--adaptive", description = "course sampler only: take a pixel's 4 corner samples first and the"
            + " others only where those differ by more than 2 of 255 levels; not with --max-error")
    boolean adaptive;
    @Option(names = "--max-error", paramLabel = "LEVELS", description = "0 to 255: take a pixel's samples in batches"
            + " of 4 until the estimated standard error of its mean is below LEVELS (of 255), at most N x N (-s);"
            + " 0 takes them all")
    Float maxError;
    @Option(names = "--min-samples", paramLabel = "N", description = "with --max-error: 2 to "
            + RenderLimits.MAX_SUPERSAMPLE * RenderLimits.MAX_SUPERSAMPLE + " samples every pixel takes first"
            + " (default: " + StopRule.ErrorBelow.DEFAULT_MIN_SAMPLES + ")")
    Integer minSamples;
    @Option(names = "--smooth", negatable = true,
            description = "shade meshes smooth (--smooth; without vn normals they are computed) or flat (--no-smooth);"
                    + " default: smooth where the file has vn normals")
    Boolean smooth;
    @Option(names = { "-t", "--threads" }, paramLabel = "N", description = "render threads (default: all cores)")
    Integer threads;
    @Option(names = "--engine", paramLabel = "E", description = "compiled (default) or course")
    String engine = "compiled";
    @Option(names = "--progress", description = "show the progress bar even when standard error is not a terminal")
    boolean progress;
    @Option(names = "--quiet", description = "print nothing but errors and warnings (no progress bar, no report)")
    boolean quiet;
    @Option(names = "--impl", paramLabel = "PATH", description = "your classes: compiled (a directory or jar) or "
            + "sources (an impl folder, or a course project whose obj/bunny.obj is then the model), run before this "
            + "project's in a JVM of their own")
    Path impl;
    @Option(names = "--timeout", paramLabel = "SECONDS", defaultValue = "120", description = "with --impl: end the "
            + "render after this long and say where your code was (default: ${DEFAULT-VALUE})")
    double timeout;
    @Spec
    CommandSpec spec;
    @Option(names = "--window", description = "also show the picture in a window, when a display exists")
    boolean window;

    private final PrintStream out, err;
    /** The process's JIT policy, when this render is its process's work (null in other programs and tests). */
    private final ShortRunJit jit;

    RenderCommand(final PrintStream out, final PrintStream err, final ShortRunJit jit) {
        this.out = out;
        this.err = err;
        this.jit = jit;
    }

    /** What is rendered, ready, with how it was made. */
    private record Job(Scene scene, String what, int width, int height, int superSample, Sampling sampling,
            long loadNanos, long buildNanos) {
    }

    @Override
    public Integer call() throws UsageException, IOException, InterruptedException {
        if (!(timeout > 0) || timeout > 86_400)
            throw new UsageException("--timeout " + timeout + ": give a number of seconds above 0 (and at most a day)");
        if (impl != null)
            return ImplRun.render(impl, spec.commandLine().getParseResult().originalArgs(), model != null, timeout, quiet,
                    out, err);
        try (Interruption interruption = new Interruption(err)) {
            return render(interruption);
        }
    }

    private int render(final Interruption interruption) throws UsageException, IOException {
        final boolean courseEngine = check();
        final Job job = load(courseEngine);
        if (jit != null)
            jit.settle((long) job.width * job.height * job.superSample * job.superSample);
        final int threadCount = threads == null ? Runtime.getRuntime().availableProcessors() : threads;
        final long t0 = System.nanoTime();
        final Scene compiled = courseEngine ? null : CompiledScene.of(job.scene);
        final long t1 = System.nanoTime();
        if (jit != null)
            jit.renderStarts();
        final Renderer renderer = renderer(job, compiled != null ? compiled : job.scene, courseEngine);
        final ProgressBar bar = ProgressBar.create(!quiet, progress, err,
                () -> renderer.primaryRays() + renderer.shadowRays(), t1);
        interruption.showing(bar);
        try {
            if (output.linear())
                output.writePfm(TileRenderer.renderLinear(renderer, job.width, job.height, threadCount, bar), job.width,
                        job.height);
            else
                output.writePng(TileRenderer.render(renderer, job.width, job.height, threadCount, bar), job.width,
                        job.height);
        } catch (final RenderException e) {
            bar.finish();
            err.println("raytracer: " + e.getMessage());
            return FAILED;
        } catch (final IOException e) {
            bar.finish();
            err.println("raytracer: cannot write '" + output.describe() + "': " + e.getMessage());
            return FAILED;
        }
        bar.finish();
        if (!quiet)
            report(job, threadCount, engineName(courseEngine, compiled, job.scene), t1 - t0, System.nanoTime() - t1,
                    renderer);
        if (window && !output.toStdout() && !output.linear())
            PictureWindow.show(output.path(), err);
        return OK;
    }

    private Renderer renderer(final Job job, final Scene scene, final boolean courseEngine) {
        return new Renderer(scene, job.width, job.height, job.superSample,
                courseEngine ? Renderer.Engine.COURSE : Renderer.Engine.COMPILED).sampling(job.sampling);
    }

    /**
     * The scene's sampling with the command line's in its place where it gives one: --sampler and
     * --seed each, --adaptive or --max-error (with --min-samples) for the stop rule.
     */
    private Sampling sampling(final Sampling scene) throws UsageException {
        final SamplePattern pattern = sampler != null ? SamplePattern.byId(sampler) : scene.pattern();
        if (adaptive && pattern != SamplePattern.COURSE)
            throw new UsageException("option '--adaptive' (the corner rule) needs the course sampler, not "
                    + pattern.id() + (sampler == null ? " (the scene's; give --sampler course)" : "")
                    + "; use --max-error LEVELS with it");
        if (seed != null && pattern == SamplePattern.COURSE)
            err.println("raytracer: warning: --seed moves only the " + SamplePattern.listed(SamplePattern.seeded(), "and")
                    + " samplers' samples; the course sampler has none to move");
        final StopRule stop = adaptive ? new StopRule.Corners(StopRule.Corners.DEFAULT_THRESHOLD)
                : maxError != null ? StopRule.ErrorBelow.of(maxError, minSamples) : scene.stop();
        return new Sampling(pattern, seed != null ? seed : scene.seed(), stop);
    }

    /** How the samples were taken, for the report: the sampler, and what an adaptive rule took. */
    private static String samplingReport(final Job job, final Renderer renderer) {
        final StringBuilder b = new StringBuilder();
        final Sampling s = job.sampling;
        if (s.pattern() != SamplePattern.COURSE)
            b.append(", ").append(s.pattern().id()).append(" sampler, seed ").append(s.seed());
        final double perPixel = (double) renderer.primaryRays() / ((long) job.width * job.height);
        final int most = job.superSample * job.superSample;
        if (s.stop() instanceof StopRule.Corners)
            b.append(String.format(Locale.ROOT, ", corner rule: %.1f samples per pixel", perPixel));
        if (s.stop() instanceof StopRule.ErrorBelow e)
            b.append(String.format(Locale.ROOT, ", error-driven below %s level%s: %.1f samples per pixel (%d to %d)",
                    e.levels(), e.levels() == 1 ? "" : "s", perPixel, Math.min(e.minSamples(), most), most));
        return b.toString();
    }

    /** The engine that rendered, for the report: a scene the engine cannot compile is the course's. */
    private static String engineName(final boolean courseEngine, final Scene compiled, final Scene scene) {
        if (courseEngine)
            return "course engine";
        if (compiled != null)
            return "compiled engine";
        return "course engine (searched and shaded by its own objects, because of the class path's own "
                + String.join(", ", CompiledScene.uncompiled(scene)) + ")";
    }

    /** What was rendered, how long each step took, how many rays it traced. */
    private void report(final Job job, final int threadCount, final String engineName, final long compileNanos,
            final long renderNanos, final Renderer renderer) {
        // With the picture on standard output, the report goes to standard error.
        final PrintStream report = output.toStdout() ? err : out;
        report.printf(Locale.ROOT, "rendered %s: %s, %dx%d, supersample %d%s, %d thread%s, %s%n",
                output.describe(), job.what, job.width, job.height, job.superSample,
                samplingReport(job, renderer), threadCount, threadCount == 1 ? "" : "s", engineName);
        final long rays = renderer.primaryRays() + renderer.shadowRays();
        final double millionsPerSecond = rays / (renderNanos / 1e3);
        // A slow implementation of the user's own traces thousands, not millions, of rays a second.
        report.printf(Locale.ROOT, "load %.1f ms, build %.1f ms, render %.1f ms (%d rays, %s M rays/s)%n",
                job.loadNanos / 1e6, (job.buildNanos + compileNanos) / 1e6, renderNanos / 1e6, rays,
                String.format(Locale.ROOT, millionsPerSecond < 0.1 ? "%.3f" : "%.1f", millionsPerSecond));
    }

    /** Checks the options before any work; returns whether the course engine was asked for. */
    private boolean check() throws UsageException {
        range("--width", width, RenderLimits.MAX_SIDE);
        range("--height", height, RenderLimits.MAX_SIDE);
        range("--supersample", superSample, RenderLimits.MAX_SUPERSAMPLE);
        range("--threads", threads, 1024);
        if (sampler != null)
            try {
                SamplePattern.byId(sampler);
            } catch (final IllegalArgumentException e) {
                throw new UsageException("option '--sampler' takes " + SamplePattern.names() + ", got '" + sampler + "'");
            }
        if (seed != null && (seed < 0 || seed > RenderLimits.MAX_SEED))
            throw new UsageException("option '--seed' must be between 0 and " + RenderLimits.MAX_SEED + ", got " + seed);
        if (maxError != null && !(maxError >= 0 && maxError <= 255))
            throw new UsageException("option '--max-error' must be between 0 and 255 levels, got " + maxError);
        if (minSamples != null && maxError == null)
            throw new UsageException("option '--min-samples' only counts with --max-error");
        final int mostSamples = RenderLimits.MAX_SUPERSAMPLE * RenderLimits.MAX_SUPERSAMPLE;
        if (minSamples != null && (minSamples < 2 || minSamples > mostSamples))
            throw new UsageException("option '--min-samples' must be between 2 and " + mostSamples
                    + " (an error needs two samples), got " + minSamples);
        if (adaptive && maxError != null)
            throw new UsageException("options '--adaptive' and '--max-error' exclude each other");
        final String chosenEngine = engine.toLowerCase(Locale.ROOT);
        if (!chosenEngine.equals("compiled") && !chosenEngine.equals("course"))
            throw new UsageException("option '--engine' takes 'compiled' or 'course', got '" + engine + "'");
        output = new ImageOutput(outputFile, format, out);
        final long w = width == null ? CourseScene.WIDTH : width, h = height == null ? CourseScene.HEIGHT : height,
                s = superSample == null ? CourseScene.SUPERSAMPLE : superSample;
        final String tooBig = RenderLimits.image(w, h, s, output.bytesPerPixel());
        if (tooBig != null)
            throw new UsageException(tooBig);
        readable(sceneFile, "scene");
        readable(model, "model");
        if (fit && sceneFile != null)
            throw new UsageException("option '--fit' frames --model in the course scene; in a scene file give the mesh "
                    + "'fit: SIZE'");
        turn = turn();
        return chosenEngine.equals("course");
    }

    /** The turn --up and --rotate ask for (up first), or null; checked. */
    private double[] turn() throws UsageException {
        if (up == null && rotate == null)
            return null;
        if (sceneFile != null)
            throw new UsageException("options '--up' and '--rotate' turn --model in the course scene; in a scene file give"
                    + " the mesh 'up: AXIS' and 'rotate: [X, Y, Z]'");
        double[] t = Orientation.NONE;
        if (up != null)
            try {
                t = Orientation.up(up);
            } catch (final IllegalArgumentException e) {
                throw new UsageException("option '--up' takes " + Orientation.AXIS_NAMES + ", got '" + up + "'");
            }
        if (rotate == null)
            return t;
        final String[] angles = rotate.split(",", -1);
        final double[] degrees = new double[3];
        try {
            if (angles.length != 3)
                throw new NumberFormatException();
            for (int i = 0; i < 3; i++) {
                degrees[i] = Double.parseDouble(angles[i].strip());
                if (!Double.isFinite(degrees[i]) || !angles[i].strip().matches("[+-]?[0-9.eE+-]+"))
                    throw new NumberFormatException();
            }
        } catch (final NumberFormatException e) {
            throw new UsageException("option '--rotate' takes three angles in degrees, X,Y,Z (as 0,180,0), got '"
                    + rotate + "'");
        }
        return Orientation.times(Orientation.rotation(degrees[0], degrees[1], degrees[2]), t);
    }

    private static void range(final String option, final Integer value, final int max) throws UsageException {
        if (value != null && (value <= 0 || value > max))
            throw new UsageException("option '" + option + "' must be between 1 and " + max + ", got " + value);
    }

    static void readable(final Path file, final String what) throws UsageException {
        if (file == null)
            return;
        if (!Files.exists(file))
            throw new UsageException("cannot read the " + what + " '" + file.normalize() + "': no such file"
                    + (file.toString().matches("[a-z]+") ? " (nor a subcommand: " + String.join(", ", Cli.subcommandNames()) + ")" : ""));
        if (Files.isDirectory(file))
            throw new UsageException("the " + what + " '" + file.normalize() + "' is a directory, not a file");
        if (!Files.isReadable(file))
            throw new UsageException("cannot read the " + what + " '" + file.normalize() + "': permission denied");
    }

    /** The scene, with the command line's sampling in place of the scene's where it gives one. */
    private Job load(final boolean courseEngine) throws UsageException {
        final SceneLoading.Loaded s = SceneLoading.load(sceneFile, model, fit, turn,
                new SceneFile.Image(width, height, superSample, output.bytesPerPixel(), smooth),
                courseEngine ? CourseScene.ModelForm.COURSE_BVH : CourseScene.ModelForm.MESH, err);
        return new Job(s.scene(), s.description(), s.width(), s.height(), s.superSample(), sampling(s.sampling()),
                s.loadNanos(), s.buildNanos());
    }

}
