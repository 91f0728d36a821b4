package raytracer.geom;

import raytracer.math.Point;
import raytracer.math.Vec3;

/** The course's factory, as a solution fills it in. */
public final class GeomFactory {

    private GeomFactory() {
    }

    public static Primitive createPlane(final Point a, final Point b, final Point c) {
        return new Plane(b.sub(a).cross(c.sub(a)), a);
    }

    public static Primitive createPlane(final Vec3 n, final Point supp) {
        return new Plane(n, supp);
    }

    public static Primitive createSphere(final Point m, final float r) {
        return new Sphere(m, r);
    }

    public static Triangle createTriangle(final Point a, final Point b, final Point c) {
        return new Triangle(a, b, c);
    }
}
