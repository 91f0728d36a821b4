package raytracer.geom;

import raytracer.kernel.SurfaceKernel;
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
        final Vec3 u = basis.u(), v = basis.v();
        final float[] f = new float[SurfaceKernel.SIZE];
        SurfaceKernel.planeUV(p.x(), p.y(), p.z(), supp.x(), supp.y(), supp.z(), u.x(), u.y(), u.z(), v.x(), v.y(), v.z(), f);
        return new Vec2(f[SurfaceKernel.UV], f[SurfaceKernel.UV + 1]);
    }

    /**
     * Spherical coordinates of the unit vector from a sphere's centre: φ = acos(z), θ = atan2(y, x),
     * u = φ / 2π, v = (π − θ) / π.
     */
    public static Vec2 computeSphereUV(final Vec3 radial) {
        final float[] f = new float[SurfaceKernel.SIZE];
        SurfaceKernel.sphereUV(radial.x(), radial.y(), radial.z(), f);
        return new Vec2(f[SurfaceKernel.UV], f[SurfaceKernel.UV + 1]);
    }
}
