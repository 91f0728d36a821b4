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
 * double, so o − c itself is exact for float inputs of similar size.
 *
 * <p>A ray whose discriminant is 0 in double only touches the sphere, and misses it. Rounding makes
 * the discriminant 0 for rays that pass outside the sphere by less than the double rounding of
 * their distance from the centre (a ray along a face of the sphere's box, a hair outside it, where
 * o − c rounds to the radius); counted as hits, those would lie outside the sphere's float box
 * ({@link ShapeBounds}), and a search that tests the box would miss what one that does not finds.
 * A ray that truly touches the sphere, and nothing more, is lost: it has no area to show.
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
        // A ray that only touches the sphere misses it (see above); so q is never 0.
        if (!(disc > 0))
            return Float.NaN;
        final double c = fx * fx + fy * fy + fz * fz - (double) r * r;
        final double q = -b - Math.copySign(Math.sqrt(disc), b);
        final float t = (float) Math.min(q, c / q);
        return t >= tmin && t <= tmax ? t : Float.NaN;
    }
}
