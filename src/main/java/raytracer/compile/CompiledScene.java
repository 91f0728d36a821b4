package raytracer.compile;

import java.util.Collection;
import java.util.Set;

import raytracer.core.Camera;
import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Obj;
import raytracer.core.Scene;
import raytracer.engine.EngineScene;
import raytracer.engine.Query;
import raytracer.engine.Shapes;
import raytracer.geom.FlatPrimitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * A course scene compiled for the engine, still usable as a course {@link Scene}: its hit and
 * occlusion queries search the compiled shapes and give exactly the hits the original scene gives
 * (the hit object is built once, for the nearest hit, by the shape's own primitive). Camera, lights
 * and background are the original scene's.
 */
public final class CompiledScene implements Scene {

    private final Scene original;
    private final EngineScene engine;
    private final Shapes shapes;
    /** Per source: the object its hits report, and the primitive that makes them. */
    private final Obj[] sourceObj;
    private final FlatPrimitive[] sourcePrimitive;
    private final ThreadLocal<Query> queries;

    CompiledScene(final Scene original, final EngineScene engine, final Obj[] sourceObj,
            final FlatPrimitive[] sourcePrimitive) {
        this.original = original;
        this.engine = engine;
        this.shapes = engine.shapes();
        this.sourceObj = sourceObj;
        this.sourcePrimitive = sourcePrimitive;
        this.queries = ThreadLocal.withInitial(shapes::query);
    }

    /**
     * The scene compiled, or null when it holds anything that is not the project's own
     * ({@link #uncompiled}). The scene must not change afterwards; the compiled copy would not see it.
     */
    public static CompiledScene of(final Scene scene) {
        return SceneCompiler.compile(scene);
    }

    /**
     * What keeps the scene from being compiled: the simple names of the classes (a user's BVH, a
     * scene class of its own) whose objects are not the project's own; empty when it compiles. Such a
     * scene is searched and shaded by its own objects, as the course's renderer does.
     */
    public static Set<String> uncompiled(final Scene scene) {
        return SceneCompiler.foreignClasses(scene);
    }

    /** The engine's description of the scene. */
    public EngineScene engine() {
        return engine;
    }

    /** The compiled shapes. */
    public Shapes shapes() {
        return shapes;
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
        final Query q = prepared(ray);
        if (!shapes.nearest(q, 0, Float.POSITIVE_INFINITY))
            return Hit.No.get();
        return record(ray, q);
    }

    /** Stops at the first object closer than distance. */
    @Override
    public boolean occluded(final Ray ray, final float distance) {
        return shapes.any(prepared(ray), 0, Math.nextDown(distance));
    }

    private Query prepared(final Ray ray) {
        final Point o = ray.base();
        final Vec3 d = ray.dir();
        return queries.get().set(o.x(), o.y(), o.z(), d.x(), d.y(), d.z());
    }

    /** The course's hit for what the query found, reporting the source's object. */
    private Hit record(final Ray ray, final Query q) {
        final int source = shapes.source(q.kind(), q.index());
        return sourcePrimitive[source].hitAt(ray, sourceObj[source], shapes.part(q.kind(), q.index()), q.t(), q.u(),
                q.v());
    }
}
