package raytracer.compile;

import raytracer.core.Camera;
import raytracer.engine.SampleTracer;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * Samples traced by the engine; a sample whose hit needs a shader or object the engine does not
 * know is shaded by the course's objects instead, through the compiled scene.
 */
final class EngineTracer implements Tracer {

    private final SampleTracer tracer;
    /** The scene's own camera, when the engine cannot cast its rays. */
    private final Camera camera;
    private final CourseTracer fallback;

    EngineTracer(final CompiledScene scene) {
        this.tracer = scene.engine().tracer();
        this.camera = scene.engine().hasCamera() ? null : scene.getCamera();
        this.fallback = new CourseTracer(scene);
    }

    @Override
    public void sample(final float x, final float y, final float[] rgb, final int at) {
        Ray ray = null;
        final boolean traced;
        if (camera == null) {
            traced = tracer.sample(x, y);
        } else {
            ray = camera.cast(x, y);
            final Point o = ray.base();
            final Vec3 d = ray.dir();
            traced = tracer.trace(o.x(), o.y(), o.z(), d.x(), d.y(), d.z());
        }
        if (traced) {
            rgb[at] = tracer.red();
            rgb[at + 1] = tracer.green();
            rgb[at + 2] = tracer.blue();
        } else {
            fallback.shade(ray != null ? ray : fallback.cast(x, y), rgb, at);
        }
    }

    @Override
    public long primaryRays() {
        return tracer.primaryRays() + fallback.primaryRays();
    }

    @Override
    public long shadowRays() {
        return tracer.shadowRays() + fallback.shadowRays();
    }

    @Override
    public SearchTests searchTests() {
        return new SearchTests(tracer.primaryRays(), tracer.primaryQuery().boxTests(),
                tracer.primaryQuery().triangleTests(), tracer.shadowRays(), tracer.shadowQuery().boxTests(),
                tracer.shadowQuery().triangleTests());
    }
}
