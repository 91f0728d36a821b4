package raytracer.app;

import java.io.FileNotFoundException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

import raytracer.core.Scene;
import raytracer.math.Vec3;
import raytracer.pixels.Sampling;
import raytracer.scene.CourseScene;
import raytracer.scene.MeshStats;
import raytracer.scene.ModelSource;
import raytracer.scene.file.SceneFile;

/**
 * The scene a command names, loaded the one way {@code render} and {@code info} share: a scene file,
 * or the course scene with the model (or the bundled one) in the bunny's place. What the user should
 * know about it (a model the file does not use, statements left out of a model, faces skipped,
 * materials missing, a model read by the class path's own reader) goes to err as warnings, each
 * naming the model or file it concerns.
 */
final class SceneLoading {

    private SceneLoading() {
    }

    /** A loaded scene, how it wants to be rendered, and what it took to load and build. */
    record Loaded(Scene scene, String description, int width, int height, int superSample, Sampling sampling,
            List<MeshStats> meshes, long loadNanos, long buildNanos) {
    }

    /**
     * The scene file, or the course scene (sceneFile null) with model (null: the bundled one), turned
     * by turn (a matrix row by row, null for none) and fitted to the bunny's place with fit, for the
     * image asked for (its meshes shaded smooth, flat or as their files say:
     * {@link SceneFile.Image#smooth()}); the course scene's model held in the given form.
     */
    static Loaded load(final Path sceneFile, final Path model, final boolean fit, final double[] turn,
            final SceneFile.Image image, final CourseScene.ModelForm form, final PrintStream err)
            throws UsageException {
        final Boolean smooth = image.smooth();
        final long t0 = System.nanoTime();
        if (sceneFile != null) {
            if (sceneFile.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".obj"))
                throw new UsageException("'" + sceneFile + "' is an OBJ model, not a scene: render it with --model "
                        + sceneFile);
            final SceneFile.Loaded s = SceneFile.load(sceneFile, model, image);
            if (model != null && !s.modelReplaced())
                err.println("raytracer: warning: " + sceneFile + " marks no mesh 'model: true', so --model " + model
                        + " is not used");
            s.meshes().forEach(m -> warn(m, err));
            return new Loaded(s.scene(), sceneFile + " (" + MeshStats.count(s.objects(), "object", "objects") + ", "
                    + MeshStats.count(s.triangles(), "mesh triangle", "mesh triangles") + ")", s.width(), s.height(),
                    s.superSample(), s.sampling(), s.meshes(), System.nanoTime() - t0, 0);
        }
        final int w = image.width() != null ? image.width() : CourseScene.WIDTH;
        final int h = image.height() != null ? image.height() : CourseScene.HEIGHT;
        try {
            final ModelSource file = model == null ? ModelSource.bundled() : ModelSource.file(model.toString());
            final ModelSource source = turn == null ? file : ModelSource.turned(file, turn);
            final CourseScene scene = CourseScene.build(fit ? ModelSource.fittedToBunny(source) : source, w, h, Vec3.ZERO,
                    form, smooth);
            warn(scene.modelStats(), err);
            if (scene.modelWarning() != null)
                err.println("raytracer: warning: " + scene.modelWarning());
            if (!scene.userClasses().isEmpty() && smooth != null)
                err.println("raytracer: warning: " + (smooth ? "--smooth" : "--no-smooth") + " changed nothing: the "
                        + "scene is the course Main's, whose OBJReader makes flat triangles");
            final int n = scene.modelTriangles();
            final String users = scene.userClasses().isEmpty() ? ""
                    : ", built as the course's Main builds it with the class path's own "
                            + String.join(", ", scene.userClasses());
            return new Loaded(scene.scene(), "course scene with "
                    + (model == null ? CourseScene.BUNDLED_MODEL + " (bundled)" : model.toString())
                    + (n < 0 ? "" : " (" + n + " triangle" + (n == 1 ? "" : "s") + ")") + users, w, h,
                    image.superSample() != null ? image.superSample() : CourseScene.SUPERSAMPLE, Sampling.COURSE,
                    List.of(scene.modelStats()), scene.loadNanos(), scene.buildNanos());
        } catch (final FileNotFoundException e) {
            throw new UsageException("cannot read the model: " + e.getMessage());
        }
    }

    private static void warn(final MeshStats mesh, final PrintStream err) {
        for (final String w : mesh.warnings())
            err.println("raytracer: warning: " + w);
    }
}
