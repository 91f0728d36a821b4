package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.def.LazyHitTest;
import raytracer.math.Constants;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/** A plane as a course solution writes it: Hesse normal form, the Triangle's lazy hit as the model. */
class Plane extends BBoxedPrimitive {

    private final Vec3 n;
    private final Point m;
    private final float d;

    Plane(final Vec3 n, final Point m) {
        super(BBox.INF);
        this.n = n.normalized();
        this.m = m;
        this.d = this.n.dot(m);
    }

    @Override
    public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return new LazyHitTest(obj) {
            private Point point;
            private float r;

            @Override
            protected boolean calculateHit() {
                final float denominator = ray.dir().dot(n);
                if (Constants.isZero(denominator))
                    return false;
                r = (d - ray.base().dot(n)) / denominator;
                return r >= Constants.EPS && r >= tmin && r <= tmax;
            }

            @Override
            public float getParameter() {
                return r;
            }

            @Override
            public Point getPoint() {
                if (point == null)
                    point = ray.eval(r).add(n.scale(0.0001f));
                return point;
            }

            @Override
            public Vec3 getNormal() {
                return n;
            }

            @Override
            public Vec2 getUV() {
                return Util.computePlaneUV(n, m, getPoint());
            }
        };
    }

    @Override
    public int hashCode() {
        return n.hashCode() ^ Float.floatToIntBits(d);
    }

    @Override
    public boolean equals(final Object other) {
        if (!(other instanceof Plane))
            return false;
        final Plane p = (Plane) other;
        return p.n.equals(n) && Constants.isEqual(p.d, d);
    }
}
