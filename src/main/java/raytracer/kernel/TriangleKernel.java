package raytracer.kernel;

/**
 * The watertight ray–triangle test of Woop, Benthin and Wald ("Watertight Ray/Triangle
 * Intersection", JCGT 2013), in the form pbrt-v4 uses: the triangle is moved into a space where the
 * ray runs along +z from the origin, and the signs of three 2D edge functions decide the hit. Edges
 * shared by two triangles are evaluated identically for both, so a ray through an edge or vertex
 * hits at least one of them. The computation is in double, so the decision is also (nearly) exact for
 * the float inputs, and the distance of a hit comes from the triangle's plane equation (its accuracy:
 * in {@link #intersect}). A hit lies in the triangle's box ({@link ShapeBounds}): the conservative box
 * test ({@link BoxKernel}) passes it up to its distance, for rays grazing the triangle too
 * ({@code ShapeBoundsTest} tries them at every scale).
 *
 * <p>What depends only on the ray (the axis permutation and the shear) is computed once in a
 * {@link PreparedRay}, at its first triangle test, and reused for every triangle it tests.
 */
public final class TriangleKernel {

    /** Index of the distance in the output array. */
    public static final int T = 0;
    /** Index of the barycentric weight of the second vertex. */
    public static final int U = 1;
    /** Index of the barycentric weight of the third vertex. */
    public static final int V = 2;

    private TriangleKernel() {
    }

    /**
     * A ray prepared for triangle tests; mutable so that one instance serves many rays. The
     * permutation and shear are computed at the ray's first triangle test: most rays of a scene
     * test none.
     */
    public static final class PreparedRay {
        float ox, oy, oz, dx, dy, dz;
        int kx, ky, kz;
        double sx, sy, o0, o1, o2;
        boolean sheared;

        /** Takes the ray o + t·d. */
        public PreparedRay set(final float ox, final float oy, final float oz, final float dx, final float dy,
                final float dz) {
            this.ox = ox;
            this.oy = oy;
            this.oz = oz;
            this.dx = dx;
            this.dy = dy;
            this.dz = dz;
            sheared = false;
            return this;
        }

        private void shear() {
            sheared = true;
            // Permute so that the dominant direction axis becomes z, keeping the winding (kx, ky).
            final float adx = Math.abs(dx), ady = Math.abs(dy), adz = Math.abs(dz);
            kz = adx > ady ? (adx > adz ? 0 : 2) : (ady > adz ? 1 : 2);
            kx = kz == 2 ? 0 : kz + 1;
            ky = kx == 2 ? 0 : kx + 1;
            o0 = pick(ox, oy, oz, kx);
            o1 = pick(ox, oy, oz, ky);
            o2 = pick(ox, oy, oz, kz);
            final double d2 = pick(dx, dy, dz, kz);
            sx = -pick(dx, dy, dz, kx) / d2;
            sy = -pick(dx, dy, dz, ky) / d2;
        }

        public float ox() {
            return ox;
        }

        public float oy() {
            return oy;
        }

        public float oz() {
            return oz;
        }

        public float dx() {
            return dx;
        }

        public float dy() {
            return dy;
        }

        public float dz() {
            return dz;
        }
    }

    /**
     * Intersects the prepared ray with the triangle whose vertices are v[i..i+2], v[i+3..i+5],
     * v[i+6..i+8].
     *
     * @param out receives the distance and the barycentric weights of the second and third vertex
     * @return whether the triangle is hit at a positive distance in [tmin, tmax]
     */
    public static boolean intersect(final PreparedRay ray, final float[] v, final int i, final float tmin, final float tmax,
            final float[] out) {
        if (!ray.sheared)
            ray.shear();
        final int kx = ray.kx, ky = ray.ky, kz = ray.kz;
        final double sx = ray.sx, sy = ray.sy;
        // Vertices relative to the origin, permuted and sheared. In double, the differences of float
        // coordinates are exact and the edge functions nearly so: a ray is classified as its float
        // inputs say, even far away from a small triangle.
        final double p0z = v[i + kz] - ray.o2, p1z = v[i + 3 + kz] - ray.o2, p2z = v[i + 6 + kz] - ray.o2;
        final double p0x = v[i + kx] - ray.o0 + sx * p0z, p0y = v[i + ky] - ray.o1 + sy * p0z;
        final double p1x = v[i + 3 + kx] - ray.o0 + sx * p1z, p1y = v[i + 3 + ky] - ray.o1 + sy * p1z;
        final double p2x = v[i + 6 + kx] - ray.o0 + sx * p2z, p2y = v[i + 6 + ky] - ray.o1 + sy * p2z;

        final double e0 = p1x * p2y - p1y * p2x;
        final double e1 = p2x * p0y - p2y * p0x;
        final double e2 = p0x * p1y - p0y * p1x;
        if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0))
            return false;
        final double det = e0 + e1 + e2;
        if (det == 0)
            return false;

        // The line meets the triangle. Its distance is the ray–plane distance in double. The numerator,
        // the origin's height above the plane, comes from exact differences of float coordinates: it
        // is accurate, and its sign says reliably whether the hit is ahead. The denominator n·d cancels
        // for a ray grazing the plane: its relative error, about 10⁻¹⁶ over the cosine of the ray's
        // angle to the normal, stays below a float's rounding only while that cosine exceeds about
        // 10⁻⁸; nearer the plane's direction the distance may be off by more than an ulp.
        final double ax = v[i], ay = v[i + 1], az = v[i + 2];
        final double ux = v[i + 3] - ax, uy = v[i + 4] - ay, uz = v[i + 5] - az;
        final double wx = v[i + 6] - ax, wy = v[i + 7] - ay, wz = v[i + 8] - az;
        final double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
        final double t = (nx * (ax - ray.ox) + ny * (ay - ray.oy) + nz * (az - ray.oz))
                / (nx * ray.dx + ny * ray.dy + nz * ray.dz);
        final float tf = (float) t;
        // Written so that NaN and infinity (from a zero or non-finite direction) are misses.
        if (!(t > 0 && tf < Float.POSITIVE_INFINITY && tf >= tmin && tf <= tmax))
            return false;
        out[T] = tf;
        out[U] = (float) (e1 / det);
        out[V] = (float) (e2 / det);
        return true;
    }

    /** Intersects the ray o + t·d with one triangle; see {@link #intersect(PreparedRay, float[], int, float, float, float[])}. */
    public static boolean intersect(final float ox, final float oy, final float oz, final float dx,
            final float dy, final float dz, final float[] v, final int i, final float tmin,
            final float tmax, final float[] out) {
        return intersect(new PreparedRay().set(ox, oy, oz, dx, dy, dz), v, i, tmin, tmax, out);
    }

    private static float pick(final float x, final float y, final float z, final int k) {
        return k == 0 ? x : k == 1 ? y : z;
    }
}
