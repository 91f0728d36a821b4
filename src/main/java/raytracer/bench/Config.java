package raytracer.bench;

import java.io.FileNotFoundException;

import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.compile.CompiledScene;
import raytracer.scene.CourseScene;

/** One way of rendering: which accelerator or engine, how many samples, how many threads. */
record Config(Accelerator accelerator, int superSample, int threads, boolean adaptive) {


    Config(final Accelerator accelerator, final int superSample, final int threads) {
        this(accelerator, superSample, threads, false);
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
        return accelerator.label + ", " + superSample + "x" + superSample + (adaptive ? " adaptive" : "") + " spp, "
                + threads + " thread" + (threads == 1 ? "" : "s");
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
                accelerator.compiled ? Renderer.Engine.COMPILED : Renderer.Engine.COURSE);
        return adaptive ? r.adaptive(Renderer.ADAPTIVE_THRESHOLD) : r;
    }
}
