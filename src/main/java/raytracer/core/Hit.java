package raytracer.core;

import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/** The result of intersecting a ray with something. */
public interface Hit {

    /**
     * A hit that only says whether something was hit; it has no geometry, so every getter other
     * than {@link #hits()} throws {@link UnsupportedOperationException}.
     */
    class Default implements Hit {
        private final boolean hits;

        protected Default(final boolean hits) {
            this.hits = hits;
        }

        @Override
        public final boolean hits() {
            return hits;
        }

        @Override
        public final float getParameter() {
            throw new UnsupportedOperationException("a " + this + " has no distance");
        }

        @Override
        public final Point getPoint() {
            throw new UnsupportedOperationException("a " + this + " has no point");
        }

        @Override
        public final Vec3 getNormal() {
            throw new UnsupportedOperationException("a " + this + " has no normal");
        }

        @Override
        public final Vec2 getUV() {
            throw new UnsupportedOperationException("a " + this + " has no texture coordinates");
        }

        @Override
        public final Obj get() {
            throw new UnsupportedOperationException("a " + this + " has no object");
        }

        @Override
        public String toString() {
            return hits ? "Hit.Yes" : "Hit.No";
        }
    }

    /** The shared hit that says "something was hit". */
    final class Yes {
        private static final Hit YES = new Default(true);

        public static final Hit get() {
            return YES;
        }
    }

    /** The shared hit that says "nothing was hit". */
    final class No {
        private static final Hit NO = new Default(false);

        public static final Hit get() {
            return NO;
        }
    }

    boolean hits();

    /** The distance along the (unit) ray to the hit. */
    float getParameter();

    Point getPoint();

    /** The unit surface normal at the hit. */
    Vec3 getNormal();

    Vec2 getUV();

    /** The object that was hit. */
    Obj get();

    /**
     * The hit's point on the surface itself. The project's hits report {@link #getPoint()} as the
     * course's do, lifted 10<sup>−4</sup> off the surface along the normal for shadow rays written for
     * the course ({@link FloatError#coursePoint}); this is the point before that lift, reconstructed
     * on the surface. For other hits it is {@link #getPoint()}.
     */
    default Point getSurfacePoint() {
        return getPoint();
    }

    /**
     * A bound, per coordinate, on how far {@link #getSurfacePoint()} may lie from the exact surface
     * point; rays leaving the surface start just beyond it ({@link FloatError#offsetOrigin}). The
     * project's primitives derive it from how they compute the point; for other hits it is assumed
     * to be a few hundred roundings of the point's coordinates.
     */
    default Vec3 getPointError() {
        return FloatError.assumedError(getSurfacePoint());
    }

    /**
     * The normal of the surface itself. It is {@link #getNormal()} except where that is a shading
     * normal (a smooth-shaded mesh interpolates its corners' normals); rays leaving the surface are
     * offset along this one.
     */
    default Vec3 getGeometricNormal() {
        return getNormal();
    }

    /**
     * Where rays toward the lights start: the surface point, or for a smooth-shaded triangle that
     * point lifted toward the curved surface its normals describe (see {@code SurfaceKernel.shadowPoint}).
     */
    default Point getShadowPoint() {
        return getSurfacePoint();
    }
}
