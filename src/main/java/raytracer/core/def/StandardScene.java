package raytracer.core.def;

import java.util.Collection;

import raytracer.core.Camera;
import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Scene;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Ray;
import raytracer.provenance.Own;

/** A scene with a black background; its hits are searched in [0, +∞). */
public class StandardScene implements Scene, Own {

    private final Camera camera;
    private final Collection<LightSource> lights;
    private final Primitive accel;

    public StandardScene(final Camera camera, final Collection<LightSource> lights, final Primitive accel) {
        this.camera = camera;
        this.lights = lights;
        this.accel = accel;
    }

    @Override
    public Color getBackground() {
        return Color.BLACK;
    }

    @Override
    public Camera getCamera() {
        return camera;
    }

    @Override
    public Collection<LightSource> getLightSources() {
        return lights;
    }

    /** The primitive (usually an accelerator) holding the scene's objects. */
    public Primitive getAccelerator() {
        return accel;
    }

    @Override
    public Hit hit(final Ray ray) {
        return accel.hit(ray, null, 0, Float.POSITIVE_INFINITY);
    }
}
