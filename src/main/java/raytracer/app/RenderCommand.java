package raytracer.app;

import java.awt.GraphicsEnvironment;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.PrintStream;
import java.util.Locale;

import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.ImageIcon;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;

import raytracer.core.Renderer;
import raytracer.image.Png;
import raytracer.engine.CompiledScene;
import raytracer.math.Vec3;
import raytracer.render.CountingScene;
import raytracer.render.RenderException;
import raytracer.render.TileRenderer;
import raytracer.scene.CourseScene;

/** Renders the course scene as the command line asks and reports what it did and how long it took. */
public final class RenderCommand {

    public static final int OK = 0, FAILED = 1, USAGE = 2;

    /** The spread of a pixel's corner samples (0–1 scale) below which --adaptive takes no more. */
    static final float ADAPTIVE_THRESHOLD = 2 / 255f;

    private RenderCommand() {
    }

    /** Runs the command; returns the exit code. */
    public static int run(final String[] args, final PrintStream out, final PrintStream err) {
        final RenderOptions o;
        try {
            o = RenderOptions.parse(args);
        } catch (final UsageException e) {
            err.println("raytracer: " + e.getMessage());
            return USAGE;
        }
        if (o.help) {
            out.println(RenderOptions.HELP);
            return OK;
        }
        final CourseScene scene;
        try {
            scene = CourseScene.build(o.model, o.width, o.height, Vec3.ZERO,
                    o.courseEngine ? CourseScene.ModelForm.COURSE_BVH : CourseScene.ModelForm.MESH);
        } catch (final FileNotFoundException e) {
            err.println("raytracer: cannot read the model: " + e.getMessage());
            return USAGE;
        } catch (final IllegalArgumentException e) {
            err.println("raytracer: " + e.getMessage());
            return USAGE;
        }
        final int[] pixels;
        final long t0 = System.nanoTime();
        final CountingScene counted = new CountingScene(
                o.courseEngine ? scene.scene() : CompiledScene.compile(scene.scene()));
        final long t1 = System.nanoTime();
        final ProgressBar bar = ProgressBar.forTerminal(!o.quiet, err, counted, t1);
        try {
            // The scene is compiled above (or not, for the course engine): the renderer traces it as given.
            final Renderer renderer = new Renderer(counted, o.width, o.height, o.superSample, Renderer.Engine.COURSE);
            pixels = TileRenderer.render(o.adaptive ? renderer.adaptive(ADAPTIVE_THRESHOLD) : renderer, o.width, o.height,
                    o.threads, bar);
        } catch (final RenderException e) {
            bar.finish();
            err.println("raytracer: " + e.getMessage());
            return FAILED;
        }
        bar.finish();
        final long compileNanos = t1 - t0, renderNanos = System.nanoTime() - t1;
        try {
            Png.writeAtomically(pixels, o.width, o.height, o.output);
        } catch (final IOException e) {
            err.println("raytracer: cannot write '" + o.output + "': " + e.getMessage());
            return FAILED;
        }
        out.printf(Locale.ROOT,
                "rendered %s: course scene with %s (%d triangle%s), %dx%d, supersample %d%s, %d threads, %s engine%n",
                o.output, o.model == null ? CourseScene.BUNDLED_MODEL + " (bundled)" : o.model,
                scene.modelTriangles(), scene.modelTriangles() == 1 ? "" : "s", o.width, o.height, o.superSample,
                o.adaptive ? " (adaptive)" : "", o.threads,
                o.courseEngine ? "course" : "compiled");
        if (scene.skippedFaces() > 0)
            out.printf(Locale.ROOT, "skipped %d face%s of the model that %s no area%n", scene.skippedFaces(),
                    scene.skippedFaces() == 1 ? "" : "s", scene.skippedFaces() == 1 ? "has" : "have");
        final long rays = counted.hitQueries() + counted.occlusionQueries();
        out.printf(Locale.ROOT, "load %.1f ms, build %.1f ms, render %.1f ms (%d rays, %.1f M rays/s)%n",
                scene.loadNanos() / 1e6, (scene.buildNanos() + compileNanos) / 1e6, renderNanos / 1e6, rays,
                rays / (renderNanos / 1e3));
        if (o.window)
            show(pixels, o, err);
        return OK;
    }

    private static void show(final int[] pixels, final RenderOptions o, final PrintStream err) {
        if (GraphicsEnvironment.isHeadless()) {
            err.println("raytracer: no display, so no window; the picture is in " + o.output);
            return;
        }
        SwingUtilities.invokeLater(() -> {
            final JFrame frame = new JFrame("raytracer: " + o.output);
            frame.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
            frame.add(new JLabel(new ImageIcon(Png.toImage(pixels, o.width, o.height))));
            frame.pack();
            frame.setVisible(true);
        });
    }
}
