package raytracer.compile;

import java.util.Collection;

import raytracer.core.Camera;
import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Scene;
import raytracer.math.Color;
import raytracer.math.Ray;

/** A scene as one thread sees it, counting that thread's queries in plain fields: no contention. */
final class CountingView implements Scene {

    private final Scene scene;
    long hits, occlusions;

    CountingView(final Scene scene) {
        this.scene = scene;
    }

    @Override
    public Color getBackground() {
        return scene.getBackground();
    }

    @Override
    public Camera getCamera() {
        return scene.getCamera();
    }

    @Override
    public Collection<LightSource> getLightSources() {
        return scene.getLightSources();
    }

    @Override
    public Hit hit(final Ray ray) {
        hits++;
        return scene.hit(ray);
    }

    @Override
    public boolean occluded(final Ray ray, final float distance) {
        occlusions++;
        return scene.occluded(ray, distance);
    }
}
