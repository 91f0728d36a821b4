package raytracer.render;

import java.util.Collection;
import java.util.concurrent.atomic.LongAdder;

import raytracer.core.Camera;
import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Scene;
import raytracer.math.Color;
import raytracer.math.Ray;

/** A scene that counts the rays traced through it: nearest-hit queries and occlusion queries. */
public final class CountingScene implements Scene {

    private final Scene scene;
    private final LongAdder hits = new LongAdder(), occlusions = new LongAdder();

    public CountingScene(final Scene scene) {
        this.scene = scene;
    }

    /** Nearest-hit queries so far: primary rays, and any a shader spawns through {@code hit}. */
    public long hitQueries() {
        return hits.sum();
    }

    /** Occlusion queries so far: shadow rays. */
    public long occlusionQueries() {
        return occlusions.sum();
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
        hits.increment();
        return scene.hit(ray);
    }

    @Override
    public boolean occluded(final Ray ray, final float distance) {
        occlusions.increment();
        return scene.occluded(ray, distance);
    }
}
