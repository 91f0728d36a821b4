package raytracer.bench;

import java.io.FileNotFoundException;
import java.util.Locale;

import raytracer.compile.CompiledScene;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.pixels.Sampling;
import raytracer.pixels.StopRule;
import raytracer.sampling.SamplePattern;
import raytracer.scene.CourseScene;

/**
 * One way of rendering: which accelerator or engine, how many samples where, how many threads, and
 * whether pixels stop early (the sampling's {@link StopRule}).
 */
record Config(Accelerator accelerator, int superSample, int threads, Sampling sampling) {

    /** Every sample of the course's grid. */
    Config(final Accelerator accelerator, final int superSample, final int threads) {
        this(accelerator, superSample, threads, Sampling.COURSE);
    }

    /** The course grid with the corner rule. */
    static Config cornerRule(final int superSample, final int threads) {
        return new Config(Accelerator.COMPILED, superSample, threads,
                Sampling.COURSE.stop(new StopRule.Corners(StopRule.Corners.DEFAULT_THRESHOLD)));
    }

    /** The compiled engine with another sampler, every sample taken or error-driven. */
    static Config sampled(final SamplePattern sampler, final int superSample, final int threads, final StopRule stop) {
        return new Config(Accelerator.COMPILED, superSample, threads,
                new Sampling(sampler, Sampling.DEFAULT_SEED, stop));
    }

    SamplePattern sampler() {
        return sampling.pattern();
    }

    boolean adaptive() {
        return sampling.stop() instanceof StopRule.Corners;
    }

    boolean errorDriven() {
        return sampling.stop() instanceof StopRule.ErrorBelow;
    }

    /** The error threshold of an error-driven configuration, in 0–255 levels. */
    float maxError() {
        return ((StopRule.ErrorBelow) sampling.stop()).levels();
    }

    /** How pixels stop early, for the tables: "", "corners" or "error < 2". */
    String stopping() {
        return adaptive() ? "corners" : errorDriven() ? String.format(Locale.ROOT, "error < %s", trim(maxError())) : "";
    }

    private static String trim(final float f) {
        return f == Math.rint(f) ? Integer.toString((int) f) : Float.toString(f);
    }

    /** Every accelerator the project has. */
    enum Accelerator {
        /** The course's SimpleAccelerator alone, every model triangle in it: linear search. */
        LIST("SimpleAccelerator only", CourseScene.ModelForm.COURSE_LIST, false),
        /** The course's BVH, traced object by object as the course does. */
        COURSE_BVH("course BVH", CourseScene.ModelForm.COURSE_BVH, false),
        /** The compiled engine, the model as one mesh. */
        COMPILED("compiled engine", CourseScene.ModelForm.MESH, true);

        final String label;
        final CourseScene.ModelForm form;
        final boolean compiled;

        Accelerator(final String label, final CourseScene.ModelForm form, final boolean compiled) {
            this.label = label;
            this.form = form;
            this.compiled = compiled;
        }
    }

    String label() {
        return accelerator.label + ", " + sampler().id() + " " + superSample + "x" + superSample
                + (stopping().isEmpty() ? "" : " (" + stopping() + ")") + " spp, " + threads + " thread"
                + (threads == 1 ? "" : "s");
    }

    Scene scene(final BenchScene scene, final int width, final int height, final boolean quick)
            throws FileNotFoundException {
        return scene.build(accelerator.form, width, height, quick);
    }

    /** The scene as it is traced: compiled for the engine, as it is for the course's path. */
    Scene traced(final Scene scene) {
        return accelerator.compiled ? CompiledScene.of(scene) : scene;
    }

    Renderer renderer(final Scene traced, final int width, final int height) {
        return new Renderer(traced, width, height, superSample,
                accelerator.compiled ? Renderer.Engine.COMPILED : Renderer.Engine.COURSE).sampling(sampling);
    }
}
