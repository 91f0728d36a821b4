package raytracer.compile;

import java.util.function.Supplier;

import raytracer.core.Scene;

/**
 * One render thread's tracer: the colour seen through image fractions (x, y) of the scene's camera
 * (where those lie is {@link raytracer.sampling}'s business). It counts the rays it traces; only its
 * own thread writes the counts.
 */
public interface Tracer {

    /** The sample's colour (r, g, b in [0, 1]) into rgb[at .. at+2]. */
    void sample(float x, float y, float[] rgb, int at);

    /** Nearest-hit rays traced so far: camera rays, and any that shaders spawn. */
    long primaryRays();

    /** Shadow rays traced so far. */
    long shadowRays();

    /** The engine's box and triangle tests so far (none for tracers that trace the course's objects). */
    default SearchTests searchTests() {
        return SearchTests.NONE;
    }

    /** Tracers that trace the scene's own objects, as the course's renderer does. */
    static Supplier<Tracer> course(final Scene scene) {
        return () -> new CourseTracer(scene);
    }

    /**
     * Tracers that trace the scene compiled into the engine, where it can be compiled; otherwise
     * (a scene class with a search of its own) through its own objects.
     */
    static Supplier<Tracer> compiled(final Scene scene) {
        final CompiledScene compiled = scene instanceof CompiledScene ? (CompiledScene) scene : SceneCompiler.compile(scene);
        return compiled == null ? course(scene) : () -> new EngineTracer(compiled);
    }
}
