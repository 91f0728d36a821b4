package raytracer.core;

import raytracer.math.Color;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * One ray's journey through a scene, with its generation: primary rays are generation 0, and each
 * {@link #spawn} adds one. Past {@link #DEPTH} a spawned trace is a terminator that hits nothing and
 * shades black, which bounds recursive shaders such as mirrors.
 */
public abstract class Trace {

    /** The highest generation that is still traced. */
    public static final int DEPTH = 4;

    private final int gen;
    private final Ray ray;
    private final Scene scene;

    private Trace(final int gen, final Ray ray, final Scene scene) {
        this.gen = gen;
        this.ray = ray;
        this.scene = scene;
    }

    /** A generation-0 trace of the ray through the scene. */
    public static Trace primary(final Scene scene, final Ray ray) {
        return new Traced(0, ray, scene);
    }

    /** A trace of the next generation from p in the unit direction dir. */
    public Trace spawn(final Point p, final Vec3 dir) {
        final int next = gen + 1;
        final Ray r = new Ray(p, dir);
        return next > DEPTH ? new Terminated(next, r, scene) : new Traced(next, r, scene);
    }

    /**
     * A trace of the next generation leaving the surface of {@code hit} in the unit direction dir;
     * its origin is the surface point moved off the surface just past its error (see
     * {@link FloatError#offsetOrigin}), so that it cannot hit that surface again where it starts.
     */
    public Trace spawn(final Hit hit, final Vec3 dir) {
        return spawn(FloatError.offsetOrigin(hit.getSurfacePoint(), hit.getPointError(), hit.getGeometricNormal(), dir),
                dir);
    }

    public int getGen() {
        return gen;
    }

    public Ray getRay() {
        return ray;
    }

    public Scene getScene() {
        return scene;
    }

    /** The nearest hit of this trace's ray. */
    public abstract Hit getHit();

    /** The colour of the nearest hit, or the scene's background when nothing is hit. */
    public abstract Color shade();

    private static final class Traced extends Trace {
        private final Hit hit;

        Traced(final int gen, final Ray ray, final Scene scene) {
            super(gen, ray, scene);
            this.hit = scene.hit(ray);
        }

        @Override
        public Hit getHit() {
            return hit;
        }

        @Override
        public Color shade() {
            return hit.hits() ? hit.get().shade(hit, this) : getScene().getBackground();
        }
    }

    private static final class Terminated extends Trace {
        Terminated(final int gen, final Ray ray, final Scene scene) {
            super(gen, ray, scene);
        }

        @Override
        public Hit getHit() {
            return Hit.No.get();
        }

        @Override
        public Color shade() {
            return Color.BLACK;
        }
    }
}
