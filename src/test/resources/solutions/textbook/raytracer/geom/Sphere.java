package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.def.LazyHitTest;
import raytracer.math.Constants;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/** A sphere as a course solution writes it: the quadratic in float, the nearer root only. */
class Sphere extends BBoxedPrimitive {

    private final Point c;
    private final float radius;

    Sphere(final Point c, final float radius) {
        super(BBox.create(c.sub(new Vec3(radius, radius, radius)), c.add(new Vec3(radius, radius, radius))));
        this.c = c;
        this.radius = radius;
    }

    @Override
    public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return new LazyHitTest(obj) {
            private Point point;
            private float r;

            @Override
            protected boolean calculateHit() {
                final Vec3 oc = ray.base().sub(c);
                final float b = 2 * ray.dir().dot(oc);
                final float k = oc.dot(oc) - radius * radius;
                final float discriminant = b * b - 4 * k;
                if (discriminant < 0)
                    return false;
                r = (-b - (float) Math.sqrt(discriminant)) / 2;
                return r >= Constants.EPS && r >= tmin && r <= tmax;
            }

            @Override
            public float getParameter() {
                return r;
            }

            @Override
            public Point getPoint() {
                if (point == null)
                    point = ray.eval(r).add(getNormal().scale(0.0001f));
                return point;
            }

            @Override
            public Vec3 getNormal() {
                return ray.eval(r).sub(c).normalized();
            }

            @Override
            public Vec2 getUV() {
                return Util.computeSphereUV(getNormal());
            }
        };
    }

    @Override
    public int hashCode() {
        return c.hashCode() ^ Float.floatToIntBits(radius);
    }

    @Override
    public boolean equals(final Object other) {
        if (!(other instanceof Sphere))
            return false;
        final Sphere s = (Sphere) other;
        return s.c.equals(c) && Constants.isEqual(s.radius, radius);
    }
}
