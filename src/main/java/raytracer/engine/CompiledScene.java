package raytracer.engine;

import java.lang.reflect.Method;
import java.util.Collection;

import raytracer.core.Camera;
import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Scene;
import raytracer.core.def.StandardScene;
import raytracer.math.Color;
import raytracer.math.Ray;

/**
 * A scene whose geometry was compiled; camera, lights and background are the original scene's.
 * Rendering through it gives shaders exactly the hits the original scene gives them.
 */
public final class CompiledScene implements Scene {

    private final Scene original;
    private final Geometry geometry;

    private CompiledScene(final Scene original, final Geometry geometry) {
        this.original = original;
        this.geometry = geometry;
    }

    /**
     * Compiles a {@link StandardScene} (or a subclass that keeps its hit and occlusion queries); any
     * other scene (its hit may be anything) is returned as it is. The scene must not change
     * afterwards: the compiled copy would not see it.
     */
    public static Scene compile(final Scene scene) {
        if (!(scene instanceof StandardScene) || !keepsQueries(scene.getClass()))
            return scene;
        return new CompiledScene(scene, GeometryBuilder.build(((StandardScene) scene).getAccelerator()));
    }

    /** Whether no class between c and StandardScene (c included) declares its own hit or occluded. */
    private static boolean keepsQueries(final Class<?> c) {
        for (Class<?> k = c; k != StandardScene.class; k = k.getSuperclass())
            for (final Method m : k.getDeclaredMethods())
                if (m.getName().equals("hit") || m.getName().equals("occluded"))
                    return false;
        return true;
    }

    public Geometry geometry() {
        return geometry;
    }

    @Override
    public Color getBackground() {
        return original.getBackground();
    }

    @Override
    public Camera getCamera() {
        return original.getCamera();
    }

    @Override
    public Collection<LightSource> getLightSources() {
        return original.getLightSources();
    }

    @Override
    public Hit hit(final Ray ray) {
        return geometry.hit(ray, null, 0, Float.POSITIVE_INFINITY);
    }

    /** Stops at the first object closer than distance. */
    @Override
    public boolean occluded(final Ray ray, final float distance) {
        return geometry.occluded(ray, 0, Math.nextDown(distance));
    }
}
