package raytracer.kernel;

/**
 * Ray–sphere intersection, returning the nearer root only (the course's semantics: a ray that
 * starts inside a sphere does not see it).
 *
 * <p>Two cancellations ruin the textbook quadratic far from the sphere: b² − c loses the
 * discriminant when the origin is far away, and −b + √disc loses the near root. Here the
 * discriminant is r² − |f − (f·d)d|² (the squared half-chord, from the perpendicular distance of the
 * centre to the ray, computed as a product of sum and difference), and the near root comes from
 * the cancellation-free pair q = −b − sign(b)√disc, roots q and c/q. The arithmetic is done in
 * double, so o − c itself is exact for any float inputs.
 */
public final class SphereKernel {

    private SphereKernel() {
    }

    /**
     * Intersects the ray o + t·d (d a unit vector) with the sphere of centre c and radius r.
     *
     * @return the distance to the nearer intersection, if it lies in [tmin, tmax]; otherwise NaN
     */
    public static float intersect(final float ox, final float oy, final float oz, final float dx,
            final float dy, final float dz, final float cx, final float cy, final float cz,
            final float r, final float tmin, final float tmax) {
        final double fx = (double) ox - cx, fy = (double) oy - cy, fz = (double) oz - cz;
        final double b = fx * dx + fy * dy + fz * dz;
        final double lx = fx - b * dx, ly = fy - b * dy, lz = fz - b * dz;
        final double perp = Math.sqrt(lx * lx + ly * ly + lz * lz);
        final double disc = (r - perp) * (r + perp);
        if (!(disc >= 0))
            return Float.NaN;
        final double c = fx * fx + fy * fy + fz * fz - (double) r * r;
        final double q = -b - Math.copySign(Math.sqrt(disc), b);
        // q = 0 only for a tangent ray from the centre's plane; both roots are then 0.
        final double near = q == 0 ? 0 : Math.min(q, c / q);
        final float t = (float) near;
        return t >= tmin && t <= tmax ? t : Float.NaN;
    }
}
