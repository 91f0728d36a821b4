package raytracer.kernel;

import static raytracer.math.FloatError.gamma;

/**
 * The watertight ray–triangle test of Woop, Benthin and Wald ("Watertight Ray/Triangle
 * Intersection", JCGT 2013), in the form pbrt-v4 uses: the triangle is moved into a space where the
 * ray runs along +z from the origin, and the signs of three 2D edge functions decide the hit. Edges
 * shared by two triangles are evaluated identically for both, so a ray through an edge or vertex
 * hits at least one of them; an edge function that rounds to exactly zero is recomputed in double.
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
     * Intersects the ray o + t·d with the triangle whose vertices are v[i..i+2], v[i+3..i+5],
     * v[i+6..i+8].
     *
     * @param out receives the distance and the barycentric weights of the second and third vertex
     * @return whether the triangle is hit at a distance in [tmin, tmax] that is provably positive
     */
    public static boolean intersect(final float ox, final float oy, final float oz, final float dx,
            final float dy, final float dz, final float[] v, final int i, final float tmin,
            final float tmax, final float[] out) {
        // Permute so that the dominant direction axis becomes z (kz), keeping the winding (kx, ky).
        final float ax = Math.abs(dx), ay = Math.abs(dy), az = Math.abs(dz);
        final int kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
        final int kx = kz == 2 ? 0 : kz + 1;
        final int ky = kx == 2 ? 0 : kx + 1;
        final float o0 = pick(ox, oy, oz, kx), o1 = pick(ox, oy, oz, ky), o2 = pick(ox, oy, oz, kz);
        final float d0 = pick(dx, dy, dz, kx), d1 = pick(dx, dy, dz, ky), d2 = pick(dx, dy, dz, kz);
        final float sx = -d0 / d2, sy = -d1 / d2, sz = 1 / d2;

        // Vertices relative to the origin, permuted.
        final float p0z = v[i + kz] - o2, p1z = v[i + 3 + kz] - o2, p2z = v[i + 6 + kz] - o2;
        final float p0x = v[i + kx] - o0 + sx * p0z, p0y = v[i + ky] - o1 + sy * p0z;
        final float p1x = v[i + 3 + kx] - o0 + sx * p1z, p1y = v[i + 3 + ky] - o1 + sy * p1z;
        final float p2x = v[i + 6 + kx] - o0 + sx * p2z, p2y = v[i + 6 + ky] - o1 + sy * p2z;

        float e0 = p1x * p2y - p1y * p2x;
        float e1 = p2x * p0y - p2y * p0x;
        float e2 = p0x * p1y - p0y * p1x;
        if (e0 == 0 || e1 == 0 || e2 == 0) {
            e0 = (float) ((double) p1x * p2y - (double) p1y * p2x);
            e1 = (float) ((double) p2x * p0y - (double) p2y * p0x);
            e2 = (float) ((double) p0x * p1y - (double) p0y * p1x);
        }
        if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0))
            return false;
        final float det = e0 + e1 + e2;
        if (det == 0)
            return false;

        // The distance, still scaled by det; compared before dividing to reject early.
        final float q0 = sz * p0z, q1 = sz * p1z, q2 = sz * p2z;
        final float tScaled = e0 * q0 + e1 * q1 + e2 * q2;
        if (det < 0 ? (tScaled >= 0 || tScaled < tmax * det) : (tScaled <= 0 || tScaled > tmax * det))
            return false;

        final float invDet = 1 / det;
        final float t = tScaled * invDet;
        final float error = distanceError(p0x, p1x, p2x, p0y, p1y, p2y, q0, q1, q2, e0, e1, e2, invDet);
        // Written so that a NaN (from a zero or non-finite direction) is a miss.
        if (!(t > error && t >= tmin && t <= tmax))
            return false;
        out[T] = t;
        out[U] = e1 * invDet;
        out[V] = e2 * invDet;
        return true;
    }

    /**
     * A conservative bound on the rounding error of t (pbrt-v4, section 6.8.4). A hit closer than
     * this may lie behind the origin, so it is not reported.
     */
    private static float distanceError(final float p0x, final float p1x, final float p2x,
            final float p0y, final float p1y, final float p2y, final float q0, final float q1,
            final float q2, final float e0, final float e1, final float e2, final float invDet) {
        final float maxZ = max(Math.abs(q0), Math.abs(q1), Math.abs(q2));
        final float maxX = max(Math.abs(p0x), Math.abs(p1x), Math.abs(p2x));
        final float maxY = max(Math.abs(p0y), Math.abs(p1y), Math.abs(p2y));
        final float deltaZ = gamma(3) * maxZ;
        final float deltaX = gamma(5) * (maxX + maxZ);
        final float deltaY = gamma(5) * (maxY + maxZ);
        final float deltaE = 2 * (gamma(2) * maxX * maxY + deltaY * maxX + deltaX * maxY);
        final float maxE = max(Math.abs(e0), Math.abs(e1), Math.abs(e2));
        return 3 * (gamma(3) * maxE * maxZ + deltaE * maxZ + deltaZ * maxE) * Math.abs(invDet);
    }

    private static float pick(final float x, final float y, final float z, final int k) {
        return k == 0 ? x : k == 1 ? y : z;
    }

    private static float max(final float a, final float b, final float c) {
        return Math.max(a, Math.max(b, c));
    }
}
