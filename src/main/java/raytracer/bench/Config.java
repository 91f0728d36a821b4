package raytracer.bench;

import java.io.FileNotFoundException;
import java.util.Locale;

import raytracer.core.Renderer;
import raytracer.core.SamplePattern;
import raytracer.core.Scene;
import raytracer.compile.CompiledScene;
import raytracer.scene.CourseScene;

/**
 * One way of rendering: which accelerator or engine, how many samples where, how many threads, and
 * whether pixels stop early: by the corner rule (adaptive, the course grid only) or when their
 * estimated standard error falls below maxError levels (negative: off).
 */
record Config(Accelerator accelerator, int superSample, int threads, boolean adaptive, SamplePattern sampler,
        float maxError) {

    Config(final Accelerator accelerator, final int superSample, final int threads) {
        this(accelerator, superSample, threads, false, SamplePattern.COURSE, -1);
    }

    /** The course grid with the corner rule. */
    static Config cornerRule(final int superSample, final int threads) {
        return new Config(Accelerator.COMPILED, superSample, threads, true, SamplePattern.COURSE, -1);
    }

    /** The compiled engine with another sampler, every sample taken (maxError negative) or error-driven. */
    static Config sampled(final SamplePattern sampler, final int superSample, final int threads, final float maxError) {
        return new Config(Accelerator.COMPILED, superSample, threads, false, sampler, maxError);
    }

    boolean errorDriven() {
        return maxError >= 0;
    }

    /** How pixels stop early, for the tables: "", "corners" or "error < 2". */
    String stopping() {
        return adaptive ? "corners" : errorDriven() ? String.format(Locale.ROOT, "error < %s", trim(maxError)) : "";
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
        return accelerator.label + ", " + sampler.id() + " " + superSample + "x" + superSample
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
        final Renderer r = new Renderer(traced, width, height, superSample,
                accelerator.compiled ? Renderer.Engine.COMPILED : Renderer.Engine.COURSE)
                .sampler(sampler, Renderer.DEFAULT_SEED);
        if (adaptive)
            return r.adaptive(Renderer.ADAPTIVE_THRESHOLD);
        return errorDriven() ? r.errorAdaptive(maxError, Renderer.ERROR_MIN_SAMPLES) : r;
    }
}
