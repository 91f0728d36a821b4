package raytracer.kernel;

import raytracer.math.FloatError;

/**
 * What a shader needs to know about a hit, computed from the shape's numbers and the ray: the point
 * on the surface with its error bound, the normal, the texture coordinates. The course's hit
 * classes and the render engine both compute them here, so they get the same bits by construction.
 *
 * <p>Results go into a caller's array at fixed places ({@link #POINT}, {@link #ERROR},
 * {@link #NORMAL}, {@link #UV}), so that a renderer can reuse one array for every hit.
 */
public final class SurfaceKernel {

    /** Where the point (x, y, z), its per-coordinate error bound, the unit normal and (u, v) go. */
    public static final int POINT = 0, ERROR = 3, NORMAL = 6, UV = 9;
    /** The length of an array that holds all of them. */
    public static final int SIZE = 11;

    private SurfaceKernel() {
    }

    /**
     * The point with barycentric weights (s, r) of vertices b and c on the triangle whose vertices
     * start at v[a], v[b], v[c], combined in double so that it lies on the triangle's plane, and its
     * error bound.
     */
    public static void trianglePoint(final float[] v, final int a, final int b, final int c, final float s,
            final float r, final float[] out) {
        final double w = 1.0 - s - r;
        for (int k = 0; k < 3; k++) {
            final float p = (float) (w * v[a + k] + s * (double) v[b + k] + r * (double) v[c + k]);
            out[POINT + k] = p;
            out[ERROR + k] = FloatError.bound(p, Math.abs(v[a + k]) + Math.abs(v[b + k]) + Math.abs(v[c + k]));
        }
    }

    /** The course's triangle normal ((c − a) × (b − a)) normalised, as its vector operations round it. */
    public static void triangleNormal(final float[] v, final int a, final int b, final int c, final float[] out) {
        final float ux = v[b] - v[a], uy = v[b + 1] - v[a + 1], uz = v[b + 2] - v[a + 2];
        final float wx = v[c] - v[a], wy = v[c + 1] - v[a + 1], wz = v[c + 2] - v[a + 2];
        normalize(wy * uz - wz * uy, wz * ux - wx * uz, wx * uy - wy * ux, out, NORMAL);
    }

    /**
     * The shading normal at barycentric weights (s, r) of the second and third corner: the corner
     * normals at n[na], n[nb], n[nc] mixed with weights (1 − s − r, s, r) and normalised, turned to
     * the side of the geometric normal g; g itself where the mix vanishes. Into out[NORMAL ..].
     */
    public static void smoothNormal(final float[] n, final int na, final int nb, final int nc, final float s,
            final float r, final float gx, final float gy, final float gz, final float[] out) {
        final float w = 1 - s - r;
        final float x = w * n[na] + s * n[nb] + r * n[nc];
        final float y = w * n[na + 1] + s * n[nb + 1] + r * n[nc + 1];
        final float z = w * n[na + 2] + s * n[nb + 2] + r * n[nc + 2];
        final float length = length(x, y, z);
        if (!(length > 0 && length < Float.POSITIVE_INFINITY)) {
            out[NORMAL] = gx;
            out[NORMAL + 1] = gy;
            out[NORMAL + 2] = gz;
            return;
        }
        final float inv = (x * gx + y * gy + z * gz < 0 ? -1 : 1) / length;
        out[NORMAL] = inv * x;
        out[NORMAL + 1] = inv * y;
        out[NORMAL + 2] = inv * z;
    }

    /**
     * Where rays toward the lights start from a smooth-shaded triangle (Hanika, "Hacking the shadow
     * terminator", 2021): the point p lifted toward the curved surface the corner normals describe,
     * the barycentric mix of p's offsets above the tangent planes at the corners, on the side of the
     * shading normal ns (the corner normals turned to it). A flat triangle's shadow rays start inside
     * its curved neighbours where the shading normal faces a light the triangle does not, and find
     * them blocking: dark bands along the terminator. The vertices start at v[a], v[b], v[c], the
     * normals at n[na], n[nb], n[nc]; into out[POINT ..].
     */
    public static void shadowPoint(final float[] v, final int a, final int b, final int c, final float[] n,
            final int na, final int nb, final int nc, final float s, final float r, final float px, final float py,
            final float pz, final float nsx, final float nsy, final float nsz, final float[] out) {
        final double w = 1.0 - s - r;
        final double mx = w * n[na] + s * (double) n[nb] + r * (double) n[nc];
        final double my = w * n[na + 1] + s * (double) n[nb + 1] + r * (double) n[nc + 1];
        final double mz = w * n[na + 2] + s * (double) n[nb + 2] + r * (double) n[nc + 2];
        final double side = mx * nsx + my * nsy + mz * nsz < 0 ? -1 : 1;
        final double da = w * side * below(v, a, n, na, side, px, py, pz);
        final double db = s * side * below(v, b, n, nb, side, px, py, pz);
        final double dc = r * side * below(v, c, n, nc, side, px, py, pz);
        final double ox = -(da * n[na] + db * n[nb] + dc * n[nc]);
        final double oy = -(da * n[na + 1] + db * n[nb + 1] + dc * n[nc + 1]);
        final double oz = -(da * n[na + 2] + db * n[nb + 2] + dc * n[nc + 2]);
        out[POINT] = (float) (px + ox);
        out[POINT + 1] = (float) (py + oy);
        out[POINT + 2] = (float) (pz + oz);
    }

    /** How far p lies below the tangent plane at the vertex v[vi] with normal side·n[ni] (0 where above). */
    private static double below(final float[] v, final int vi, final float[] n, final int ni, final double side,
            final float px, final float py, final float pz) {
        return Math.min(0, side * (((double) px - v[vi]) * n[ni] + ((double) py - v[vi + 1]) * n[ni + 1]
                + ((double) pz - v[vi + 2]) * n[ni + 2]));
    }

    /**
     * Whether the normal n faces away from a ray of direction d (n·d &gt; 0): a two-sided surface then
     * reports −n, the normal on the side the ray comes from.
     */
    public static boolean facesAway(final float nx, final float ny, final float nz, final float dx, final float dy,
            final float dz) {
        return nx * dx + ny * dy + nz * dz > 0;
    }

    /** x, y, z scaled by 1/length as {@code Vec3.normalized} rounds it, into out[at .. at+2]. */
    public static void normalize(final float x, final float y, final float z, final float[] out, final int at) {
        final float inv = 1 / length(x, y, z);
        out[at] = inv * x;
        out[at + 1] = inv * y;
        out[at + 2] = inv * z;
    }

    /** The length as {@code Vec3.norm} computes it. */
    public static float length(final float x, final float y, final float z) {
        final float s = x * x + y * y + z * z;
        return s == 1 ? 1 : (float) Math.sqrt(s);
    }

    /**
     * The hit of the ray o + t·d on the sphere of centre c and radius r: the ray's point projected
     * onto the sphere in double, its error bound, and the normal from the same radial vector.
     */
    public static void sphere(final float ox, final float oy, final float oz, final float dx, final float dy,
            final float dz, final float t, final float cx, final float cy, final float cz, final float r,
            final float[] out) {
        final double x = (double) ox - cx + (double) t * dx, y = (double) oy - cy + (double) t * dy,
                z = (double) oz - cz + (double) t * dz;
        final double length = Math.sqrt(x * x + y * y + z * z);
        final double scale = r / length;
        out[POINT] = (float) (cx + x * scale);
        out[POINT + 1] = (float) (cy + y * scale);
        out[POINT + 2] = (float) (cz + z * scale);
        out[ERROR] = FloatError.bound(out[POINT], Math.abs(cx) + r);
        out[ERROR + 1] = FloatError.bound(out[POINT + 1], Math.abs(cy) + r);
        out[ERROR + 2] = FloatError.bound(out[POINT + 2], Math.abs(cz) + r);
        out[NORMAL] = (float) (x / length);
        out[NORMAL + 1] = (float) (y / length);
        out[NORMAL + 2] = (float) (z / length);
    }

    /** Spherical coordinates of the unit normal n: u = acos(n_z) / 2π, v = (π − atan2(n_y, n_x)) / π. */
    public static void sphereUV(final float nx, final float ny, final float nz, final float[] out) {
        final double phi = Math.acos(nz);
        final double theta = Math.atan2(ny, nx);
        out[UV] = (float) (phi / (2 * Math.PI));
        out[UV + 1] = (float) ((Math.PI - theta) / Math.PI);
    }

    /**
     * The ray's point at distance t relative to the plane's support point s, computed as the course
     * computes base + t·dir (in float) but in the support point's frame; into out[at .. at+2].
     */
    public static void planeLocal(final float ox, final float oy, final float oz, final float dx, final float dy,
            final float dz, final float t, final float sx, final float sy, final float sz, final float[] out,
            final int at) {
        out[at] = 0f + (ox - sx) + t * dx;
        out[at + 1] = 0f + (oy - sy) + t * dy;
        out[at + 2] = 0f + (oz - sz) + t * dz;
    }

    /**
     * The point q (relative to the support point s, from {@link #planeLocal}) projected onto the
     * plane with unit normal n in double, which removes the error of its height, and its bound.
     */
    public static void planePoint(final float qx, final float qy, final float qz, final float sx, final float sy,
            final float sz, final float nx, final float ny, final float nz, final float[] out) {
        final double h = nx * (double) qx + ny * (double) qy + nz * (double) qz;
        out[POINT] = (float) (sx + (qx - h * nx));
        out[POINT + 1] = (float) (sy + (qy - h * ny));
        out[POINT + 2] = (float) (sz + (qz - h * nz));
        out[ERROR] = FloatError.bound(out[POINT], Math.abs(sx) + Math.abs(qx));
        out[ERROR + 1] = FloatError.bound(out[POINT + 1], Math.abs(sy) + Math.abs(qy));
        out[ERROR + 2] = FloatError.bound(out[POINT + 2], Math.abs(sz) + Math.abs(qz));
    }

    /** The coordinates of q − s along the texture axes u and w, as {@code Vec3.dot} computes them. */
    public static void planeUV(final float qx, final float qy, final float qz, final float sx, final float sy,
            final float sz, final float ux, final float uy, final float uz, final float wx, final float wy,
            final float wz, final float[] out) {
        final float x = qx - sx, y = qy - sy, z = qz - sz;
        out[UV] = x * ux + y * uy + z * uz;
        out[UV + 1] = x * wx + y * wy + z * wz;
    }

    /**
     * The texture coordinates at barycentric weights (s, r) of the second and third corner of a
     * triangle whose corners' coordinates (u, v) start at t[ta], t[tb], t[tc] (a mesh's {@code vt}):
     * mixed with weights (1 − s − r, s, r) in double, as {@link #trianglePoint} mixes the vertices.
     * Into out[UV ..].
     */
    public static void triangleUV(final float[] t, final int ta, final int tb, final int tc, final float s,
            final float r, final float[] out) {
        final double w = 1.0 - s - r;
        out[UV] = (float) (w * t[ta] + s * (double) t[tb] + r * (double) t[tc]);
        out[UV + 1] = (float) (w * t[ta + 1] + s * (double) t[tb + 1] + r * (double) t[tc + 1]);
    }
}
