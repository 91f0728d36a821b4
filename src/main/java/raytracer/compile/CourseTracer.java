package raytracer.compile;

import raytracer.core.Camera;
import raytracer.core.Scene;
import raytracer.core.Trace;
import raytracer.math.Color;
import raytracer.math.Ray;

/** Samples as the course's renderer takes them: the camera's ray traced and shaded by the scene's objects. */
final class CourseTracer implements Tracer {

    private final Camera camera;
    private final CountingView scene;

    CourseTracer(final Scene scene) {
        this.camera = scene.getCamera();
        this.scene = new CountingView(scene);
    }

    @Override
    public void sample(final float x, final float y, final float[] rgb, final int at) {
        shade(cast(x, y), rgb, at);
    }

    /** The camera's ray through image fractions (x, y). */
    Ray cast(final float x, final float y) {
        return camera.cast(x, y);
    }

    /** The colour the scene's objects give the ray. */
    void shade(final Ray ray, final float[] rgb, final int at) {
        final Color c = Trace.primary(scene, ray).shade();
        rgb[at] = c.x();
        rgb[at + 1] = c.y();
        rgb[at + 2] = c.z();
    }

    @Override
    public long primaryRays() {
        return scene.hits;
    }

    @Override
    public long shadowRays() {
        return scene.occlusions;
    }
}
