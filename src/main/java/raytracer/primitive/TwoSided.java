package raytracer.primitive;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.GeometrySink;
import raytracer.geom.TriangleHit;
import raytracer.kernel.SurfaceKernel;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/**
 * A primitive seen from both sides: its hits report the normal on the side the ray comes from, so
 * a face is lit whichever way its vertices are wound. The course's triangle makes clockwise faces
 * the front ((c − a) × (b − a)); OBJ files are written counter-clockwise, and some mix both. Which
 * side a hit reports is decided here (by {@link SurfaceKernel#facesAway}), for every engine alike.
 */
public final class TwoSided implements FlatPrimitive {

    private final FlatPrimitive inner;

    public TwoSided(final FlatPrimitive inner) {
        if (inner == null)
            throw new IllegalArgumentException("a two-sided primitive needs a primitive, got null");
        this.inner = inner;
    }

    /** The primitive seen from both sides. */
    public FlatPrimitive inner() {
        return inner;
    }

    @Override
    public BBox bbox() {
        return inner.bbox();
    }

    @Override
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return facing(ray, inner.hit(ray, obj, tmin, tmax));
    }

    @Override
    public Hit hitWithin(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return facing(ray, inner.hitWithin(ray, obj, tmin, tmax));
    }

    @Override
    public void flatten(final GeometrySink sink) {
        inner.flatten(sink);
    }

    @Override
    public Hit hitAt(final Ray ray, final Obj obj, final int part, final float t, final float u, final float v) {
        return facing(ray, inner.hitAt(ray, obj, part, t, u, v));
    }

    /** The hit as the inner primitive reported it, before it was turned to the ray's side. */
    static Hit unwrapped(final Hit hit) {
        Hit h = hit;
        while (h instanceof Flipped)
            h = ((Flipped) h).hit;
        return h;
    }

    /** The hit seen from the ray's side: decided by the surface's own normal, not a shading normal. */
    private static Hit facing(final Ray ray, final Hit hit) {
        if (!hit.hits())
            return hit;
        final Vec3 g = hit.getGeometricNormal(), d = ray.dir();
        return SurfaceKernel.facesAway(g.x(), g.y(), g.z(), d.x(), d.y(), d.z()) ? new Flipped(ray, hit) : hit;
    }

    /**
     * A hit with its normals turned to the other side, and its course point lifted to that side;
     * everything else is the hit's own.
     */
    private static final class Flipped implements Hit {
        private final Ray ray;
        private final Hit hit;
        private final Vec3 normal, geometricNormal;
        private Point point;

        Flipped(final Ray ray, final Hit hit) {
            this.ray = ray;
            this.hit = hit;
            this.normal = hit.getNormal().neg();
            this.geometricNormal = hit.getGeometricNormal().neg();
        }

        @Override
        public Vec3 getGeometricNormal() {
            return geometricNormal;
        }

        @Override
        public Point getShadowPoint() {
            return hit instanceof TriangleHit ? ((TriangleHit) hit).shadowPoint(normal) : hit.getShadowPoint();
        }

        @Override
        public boolean hits() {
            return true;
        }

        @Override
        public float getParameter() {
            return hit.getParameter();
        }

        @Override
        public Point getPoint() {
            if (point == null)
                point = FloatError.coursePoint(ray, hit.getParameter(), geometricNormal);
            return point;
        }

        @Override
        public Point getSurfacePoint() {
            return hit.getSurfacePoint();
        }

        @Override
        public Vec3 getNormal() {
            return normal;
        }

        @Override
        public Vec2 getUV() {
            return hit.getUV();
        }

        @Override
        public Obj get() {
            return hit.get();
        }

        @Override
        public Vec3 getPointError() {
            return hit.getPointError();
        }
    }

    @Override
    public String toString() {
        return "TwoSided[" + inner + "]";
    }
}
