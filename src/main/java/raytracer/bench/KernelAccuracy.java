package raytracer.bench;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;

import raytracer.kernel.PlaneKernel;
import raytracer.kernel.SphereKernel;
import raytracer.kernel.TriangleKernel;

/**
 * The geometry kernels against an exact reference (BigDecimal, from the same float inputs), next to
 * the textbook float versions they replace: seeded random rays at distances 1 … 10⁵ and world
 * offsets 0 … 10⁵, half of them aimed to hit, half to miss by a clear margin.
 */
final class KernelAccuracy {

    private static final MathContext MC = MathContext.DECIMAL128;

    /** One row of the table. */
    record Row(String shape, String kernel, int rays, double medianError, double maxError, double falseMisses,
            double falseHits) {
    }

    private interface Kernel {
        /** The distance found, or NaN for a miss. */
        float distance(float[] ray, float[] shape);
    }

    private KernelAccuracy() {
    }

    static List<Row> measure(final int rays, final long seed) {
        final List<Row> rows = new ArrayList<>();
        rows.add(run("sphere", "project (double, cancellation-free)", rays, seed, KernelAccuracy::sphereCase,
                (r, s) -> SphereKernel.intersect(r[0], r[1], r[2], r[3], r[4], r[5], s[0], s[1], s[2], s[3], 0,
                        Float.POSITIVE_INFINITY)));
        rows.add(run("sphere", "textbook float quadratic", rays, seed, KernelAccuracy::sphereCase,
                KernelAccuracy::textbookSphere));
        final float[] out = new float[3];
        rows.add(run("triangle", "project (watertight)", rays, seed, KernelAccuracy::triangleCase,
                (r, s) -> TriangleKernel.intersect(r[0], r[1], r[2], r[3], r[4], r[5], s, 0, 0, Float.POSITIVE_INFINITY, out)
                        ? out[TriangleKernel.T]
                        : Float.NaN));
        rows.add(run("triangle", "textbook Möller–Trumbore", rays, seed, KernelAccuracy::triangleCase,
                KernelAccuracy::mollerTrumbore));
        rows.add(run("plane", "project (double)", rays, seed, KernelAccuracy::planeCase,
                (r, s) -> PlaneKernel.intersect(r[0], r[1], r[2], r[3], r[4], r[5], s[0], s[1], s[2], s[3], s[4], s[5], 0,
                        Float.POSITIVE_INFINITY)));
        rows.add(run("plane", "textbook float (d − n·o) / n·d", rays, seed, KernelAccuracy::planeCase,
                KernelAccuracy::textbookPlane));
        return rows;
    }

    /** A generated case: ray (o, d), shape parameters, and the exact distance (NaN: a miss). */
    private record Case(float[] ray, float[] shape, double exact) {
    }

    private interface Generator {
        Case next(SplittableRandom random, boolean hit);
    }

    private static Row run(final String shape, final String kernel, final int rays, final long seed,
            final Generator generator, final Kernel k) {
        final SplittableRandom random = new SplittableRandom(seed);
        final double[] errors = new double[rays];
        int compared = 0, falseMisses = 0, falseHits = 0, hits = 0, misses = 0;
        for (int i = 0; i < rays; i++) {
            final Case c = generator.next(random, i % 2 == 0);
            final float t = k.distance(c.ray, c.shape);
            if (Double.isNaN(c.exact)) {
                misses++;
                if (!Float.isNaN(t))
                    falseHits++;
            } else {
                hits++;
                if (Float.isNaN(t))
                    falseMisses++;
                else
                    errors[compared++] = Math.abs(t - c.exact) / c.exact;
            }
        }
        final double[] e = Arrays.copyOf(errors, compared);
        Arrays.sort(e);
        return new Row(shape, kernel, rays, compared == 0 ? Double.NaN : e[compared / 2],
                compared == 0 ? Double.NaN : e[compared - 1], (double) falseMisses / Math.max(1, hits),
                (double) falseHits / Math.max(1, misses));
    }

    private static double logUniform(final SplittableRandom random, final double lo, final double hi) {
        return Math.pow(10, random.nextDouble(Math.log10(lo), Math.log10(hi)));
    }

    private static float[] unit(final SplittableRandom random) {
        while (true) {
            final double x = random.nextDouble(-1, 1), y = random.nextDouble(-1, 1), z = random.nextDouble(-1, 1);
            final double n = Math.sqrt(x * x + y * y + z * z);
            if (n > 0.1 && n <= 1)
                return new float[] { (float) (x / n), (float) (y / n), (float) (z / n) };
        }
    }

    private static float[] offset(final SplittableRandom random) {
        final double o = random.nextInt(4) == 0 ? 0 : logUniform(random, 1, 1e5);
        final float[] u = unit(random);
        return new float[] { (float) (o * u[0]), (float) (o * u[1]), (float) (o * u[2]) };
    }

    private static BigDecimal big(final float f) {
        return new BigDecimal(f);
    }

    private static BigDecimal dot(final BigDecimal[] a, final BigDecimal[] b) {
        return a[0].multiply(b[0]).add(a[1].multiply(b[1])).add(a[2].multiply(b[2]));
    }

    private static BigDecimal[] big(final float[] v, final int at) {
        return new BigDecimal[] { big(v[at]), big(v[at + 1]), big(v[at + 2]) };
    }

    private static BigDecimal[] sub(final BigDecimal[] a, final BigDecimal[] b) {
        return new BigDecimal[] { a[0].subtract(b[0]), a[1].subtract(b[1]), a[2].subtract(b[2]) };
    }

    private static BigDecimal[] cross(final BigDecimal[] a, final BigDecimal[] b) {
        return new BigDecimal[] { a[1].multiply(b[2]).subtract(a[2].multiply(b[1])),
                a[2].multiply(b[0]).subtract(a[0].multiply(b[2])), a[0].multiply(b[1]).subtract(a[1].multiply(b[0])) };
    }

    /** A unit sphere-ish of radius 0.01 … 100, the ray passing 0.5 r (hit) or 1.5 r (miss) from its centre. */
    private static Case sphereCase(final SplittableRandom random, final boolean hit) {
        final float r = (float) logUniform(random, 0.01, 100);
        final float[] c = offset(random), d = unit(random), side = unit(random);
        final double[] p = { d[1] * side[2] - d[2] * side[1], d[2] * side[0] - d[0] * side[2], d[0] * side[1] - d[1] * side[0] };
        final double pn = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        final double aim = (hit ? 0.5 : 1.5) * r, back = logUniform(random, 1, 1e5) * r;
        final float[] ray = new float[6];
        for (int k = 0; k < 3; k++) {
            ray[k] = (float) (c[k] + aim * p[k] / pn - back * d[k]);
            ray[3 + k] = d[k];
        }
        final float[] shape = { c[0], c[1], c[2], r };
        final BigDecimal[] f = sub(big(ray, 0), big(shape, 0)), dir = big(ray, 3);
        final BigDecimal a = dot(dir, dir), b = dot(f, dir);
        final BigDecimal disc = b.pow(2).subtract(a.multiply(dot(f, f).subtract(big(r).pow(2))));
        final double exact = disc.signum() < 0 ? Double.NaN
                : b.negate().subtract(disc.sqrt(MC)).divide(a, MC).doubleValue();
        return new Case(ray, shape, exact > 0 ? exact : Double.NaN);
    }

    /**
     * A triangle of size 0.1 … 10, the ray aimed well inside (hit) or well outside (miss); whether the
     * float ray really hits is decided exactly.
     */
    private static Case triangleCase(final SplittableRandom random, final boolean hit) {
        final float size = (float) logUniform(random, 0.1, 10);
        final float[] o = offset(random);
        final float[] v = new float[9];
        for (int k = 0; k < 9; k++)
            v[k] = o[k % 3] + (float) random.nextDouble(-1, 1) * size;
        double u, w;
        if (hit) {
            u = random.nextDouble(0.1, 0.8);
            w = random.nextDouble(0.1, 0.9 - u);
        } else {
            u = random.nextDouble(-1, -0.1);
            w = random.nextDouble(-1, 2);
        }
        final double[] target = new double[3];
        for (int k = 0; k < 3; k++)
            target[k] = (1 - u - w) * v[k] + u * v[3 + k] + w * v[6 + k];
        final float[] d = unit(random);
        final double back = logUniform(random, 1, 1e5);
        final float[] ray = new float[6];
        for (int k = 0; k < 3; k++) {
            ray[k] = (float) (target[k] - back * d[k]);
            ray[3 + k] = d[k];
        }
        final BigDecimal[] a = big(v, 0), b = big(v, 3), c = big(v, 6), n = cross(sub(b, a), sub(c, a));
        final BigDecimal[] origin = big(ray, 0), dir = big(ray, 3);
        final BigDecimal den = dot(n, dir);
        if (den.signum() == 0)
            return new Case(ray, v, Double.NaN);
        final BigDecimal t = dot(n, sub(a, origin)).divide(den, MC);
        // Inside exactly when the point of the float ray on the plane is on the inner side of all edges.
        final BigDecimal[] p = { origin[0].add(t.multiply(dir[0])), origin[1].add(t.multiply(dir[1])),
                origin[2].add(t.multiply(dir[2])) };
        final int s0 = dot(cross(sub(b, a), sub(p, a)), n).signum(), s1 = dot(cross(sub(c, b), sub(p, b)), n).signum(),
                s2 = dot(cross(sub(a, c), sub(p, c)), n).signum();
        final boolean inside = s0 >= 0 && s1 >= 0 && s2 >= 0;
        return new Case(ray, v, inside && t.signum() > 0 ? t.doubleValue() : Double.NaN);
    }

    /** A plane, the ray towards it at 10⁻³ … 1 rad (hit) or away from it (miss). */
    private static Case planeCase(final SplittableRandom random, final boolean hit) {
        final float[] n = unit(random), s = offset(random);
        final float[] along = unit(random);
        final double dn = along[0] * n[0] + along[1] * n[1] + along[2] * n[2];
        final double[] t = { along[0] - dn * n[0], along[1] - dn * n[1], along[2] - dn * n[2] };
        final double tn = Math.sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        final double angle = logUniform(random, 1e-3, 1), back = logUniform(random, 1, 1e5);
        final float[] ray = new float[6];
        for (int k = 0; k < 3; k++) {
            final double dir = Math.cos(angle) * t[k] / tn + (hit ? -1 : 1) * Math.sin(angle) * n[k];
            ray[3 + k] = (float) dir;
            ray[k] = (float) (s[k] - back * dir);
        }
        final float[] shape = { s[0], s[1], s[2], n[0], n[1], n[2] };
        final BigDecimal[] nb = big(shape, 3);
        final BigDecimal den = dot(nb, big(ray, 3));
        final double exact = den.signum() == 0 ? Double.NaN
                : dot(nb, sub(big(shape, 0), big(ray, 0))).divide(den, MC).doubleValue();
        return new Case(ray, shape, exact > 0 ? exact : Double.NaN);
    }

    private static float textbookSphere(final float[] r, final float[] s) {
        final float fx = r[0] - s[0], fy = r[1] - s[1], fz = r[2] - s[2];
        final float b = fx * r[3] + fy * r[4] + fz * r[5];
        final float c = fx * fx + fy * fy + fz * fz - s[3] * s[3];
        final float disc = b * b - c;
        if (disc < 0)
            return Float.NaN;
        final float t = -b - (float) Math.sqrt(disc);
        return t > 0 ? t : Float.NaN;
    }

    private static float mollerTrumbore(final float[] r, final float[] v) {
        final float e1x = v[3] - v[0], e1y = v[4] - v[1], e1z = v[5] - v[2];
        final float e2x = v[6] - v[0], e2y = v[7] - v[1], e2z = v[8] - v[2];
        final float px = r[4] * e2z - r[5] * e2y, py = r[5] * e2x - r[3] * e2z, pz = r[3] * e2y - r[4] * e2x;
        final float det = e1x * px + e1y * py + e1z * pz;
        if (Math.abs(det) < 1e-8f)
            return Float.NaN;
        final float inv = 1 / det;
        final float tx = r[0] - v[0], ty = r[1] - v[1], tz = r[2] - v[2];
        final float u = (tx * px + ty * py + tz * pz) * inv;
        if (u < 0 || u > 1)
            return Float.NaN;
        final float qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
        final float w = (r[3] * qx + r[4] * qy + r[5] * qz) * inv;
        if (w < 0 || u + w > 1)
            return Float.NaN;
        final float t = (e2x * qx + e2y * qy + e2z * qz) * inv;
        return t > 0 ? t : Float.NaN;
    }

    private static float textbookPlane(final float[] r, final float[] s) {
        final float den = s[3] * r[3] + s[4] * r[4] + s[5] * r[5];
        if (Math.abs(den) < 1e-5f)
            return Float.NaN;
        final float d = s[3] * s[0] + s[4] * s[1] + s[5] * s[2];
        final float t = (d - (s[3] * r[0] + s[4] * r[1] + s[5] * r[2])) / den;
        return t > 0 ? t : Float.NaN;
    }
}
