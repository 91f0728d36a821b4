package raytracer.geom;

import raytracer.math.Constants;
import raytracer.math.Point;
import raytracer.math.Vec3;
import raytracer.provenance.Own;

/** Creates the course's primitives, rejecting arguments that describe no shape. */
public final class GeomFactory implements Own {

    private GeomFactory() {
    }

    /** The plane through a, b and c, with normal (b − a) × (c − a) normalised. */
    public static Primitive createPlane(final Point a, final Point b, final Point c) {
        requireFinite(a, "a");
        requireFinite(b, "b");
        requireFinite(c, "c");
        final Vec3 n = b.sub(a).cross(c.sub(a));
        if (Constants.isZero(n.norm()))
            throw new IllegalArgumentException("the points " + a + ", " + b + ", " + c
                    + " are collinear and span no plane");
        return new Plane(n.normalized(), a);
    }

    /** The plane through supp with normal n (normalised here). */
    public static Primitive createPlane(final Vec3 n, final Point supp) {
        requireFinite(n, "normal");
        requireFinite(supp, "support point");
        if (Constants.isZero(n.norm()))
            throw new IllegalArgumentException("the plane normal " + n + " is zero");
        return new Plane(n.normalized(), supp);
    }

    public static Primitive createSphere(final Point m, final float r) {
        requireFinite(m, "centre");
        if (!Float.isFinite(r))
            throw new IllegalArgumentException("the sphere radius " + r + " is not a finite number");
        if (r <= 0)
            throw new IllegalArgumentException("the sphere radius " + r + " is not positive");
        return new Sphere(m, r);
    }

    public static Triangle createTriangle(final Point a, final Point b, final Point c) {
        requireFinite(a, "a");
        requireFinite(b, "b");
        requireFinite(c, "c");
        return new Triangle(a, b, c);
    }

    private static void requireFinite(final Point p, final String what) {
        if (p == null)
            throw new IllegalArgumentException("the point " + what + " is null");
        if (!p.isFinite())
            throw new IllegalArgumentException("the point " + what + " " + p + " is not finite");
    }

    private static void requireFinite(final Vec3 v, final String what) {
        if (v == null)
            throw new IllegalArgumentException("the " + what + " is null");
        if (!v.isFinite())
            throw new IllegalArgumentException("the " + what + " " + v + " is not finite");
    }
}
