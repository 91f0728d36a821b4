package raytracer.geom;

import raytracer.math.ONB;
import raytracer.math.Point;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/** Texture coordinates of the course's shapes. */
public final class Util {

    private Util() {
    }

    /** The coordinates of p − supp along the u and v axes of {@code ONB.fromW(n)}. */
    public static Vec2 computePlaneUV(final Vec3 n, final Point supp, final Point p) {
        return planeUV(ONB.fromW(n), supp, p);
    }

    /** {@link #computePlaneUV} with the basis computed once by the caller. */
    static Vec2 planeUV(final ONB basis, final Point supp, final Point p) {
        // (p − supp)·u and ·v, as Vec3.dot computes them, without making p − supp.
        final float x = p.x() - supp.x(), y = p.y() - supp.y(), z = p.z() - supp.z();
        final Vec3 u = basis.u(), v = basis.v();
        return new Vec2(x * u.x() + y * u.y() + z * u.z(), x * v.x() + y * v.y() + z * v.z());
    }

    /**
     * Spherical coordinates of the unit vector from a sphere's centre: φ = acos(z), θ = atan2(y, x),
     * u = φ / 2π, v = (π − θ) / π.
     */
    public static Vec2 computeSphereUV(final Vec3 radial) {
        final double phi = Math.acos(radial.z());
        final double theta = Math.atan2(radial.y(), radial.x());
        return new Vec2((float) (phi / (2 * Math.PI)), (float) ((Math.PI - theta) / Math.PI));
    }
}
