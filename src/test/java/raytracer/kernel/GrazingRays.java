package raytracer.kernel;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.Function;

import raytracer.math.FloatError;

/**
 * Shapes and rays where boxes and rounding meet: spheres and triangles from 10⁻³⁰ to 10³⁰ in size,
 * at the origin or up to 10¹⁰ of their sizes away (where c ± r rounds even in double), and a ray at
 * each that grazes it: along a face of its box, through a sphere's extreme or beside it at its
 * silhouette, through a triangle's vertex or edge, nearly in its plane or nearly along an axis, from
 * some way back. Some have a box face at exactly 0, where floats lie densest.
 */
public final class GrazingRays {

    /** A sphere, and a ray at it: origin x, y, z, direction x, y, z (of unit length in float). */
    public record Sphere(float cx, float cy, float cz, float r, float[] ray) {
        /** The kernel's distance of the ray's hit from the searches' least distance on; NaN for none. */
        public float kernelDistance() {
            return SphereKernel.intersect(ray[0], ray[1], ray[2], ray[3], ray[4], ray[5], cx, cy, cz, r, FROM, INF);
        }

        @Override
        public String toString() {
            return "sphere " + cx + ", " + cy + ", " + cz + " r " + r + ", ray " + Arrays.toString(ray);
        }
    }

    /** A triangle's vertices (9 floats), and a ray at it, as {@link Sphere#ray}. */
    public record Triangle(float[] vertices, float[] ray) {
        /** As {@link Sphere#kernelDistance}. */
        public float kernelDistance() {
            final float[] out = new float[3];
            return TriangleKernel.intersect(ray[0], ray[1], ray[2], ray[3], ray[4], ray[5], vertices, 0, FROM, INF, out)
                    ? out[TriangleKernel.T]
                    : Float.NaN;
        }

        @Override
        public String toString() {
            return "triangle " + Arrays.toString(vertices) + ", ray " + Arrays.toString(ray);
        }
    }

    private static final float INF = Float.POSITIVE_INFINITY, FROM = FloatError.MIN_HIT_DISTANCE;

    private GrazingRays() {
    }

    /** count spheres with rays at them, seeded (fewer where rays would leave float range). */
    public static List<Sphere> spheres(final long seed, final int count) {
        return made(seed, count, GrazingRays::sphere);
    }

    /** count triangles with rays at them, as {@link #spheres}. */
    public static List<Triangle> triangles(final long seed, final int count) {
        return made(seed, count, GrazingRays::triangle);
    }

    private static <T> List<T> made(final long seed, final int count, final Function<SplittableRandom, T> make) {
        final SplittableRandom r = new SplittableRandom(seed);
        final List<T> all = new ArrayList<>();
        for (int n = 0; n < count; n++) {
            final T made = make.apply(r);
            if (made != null)
                all.add(made);
        }
        return all;
    }

    /** A sphere and a ray grazing it; null where the ray would leave float range. */
    private static Sphere sphere(final SplittableRandom r) {
        final double scale = scale(r);
        final float radius = (float) (scale * r.nextDouble(0.01, 1));
        final int k = r.nextInt(3);
        final double side = r.nextBoolean() ? 1 : -1;
        final float[] c = new float[3];
        for (int axis = 0; axis < 3; axis++)
            c[axis] = (float) offset(r, scale);
        if (r.nextInt(8) == 0)
            c[k] = (float) (-side * radius);
        final float[] box = new float[6];
        ShapeBounds.sphere(c[0], c[1], c[2], radius, box, 0);
        // At the extreme on axis k, or beside it up to the box's face, or at the silhouette around it.
        final double extreme = c[k] + side * (double) radius;
        final double face = box[side > 0 ? 3 + k : k];
        final double[] target = { c[0], c[1], c[2] };
        target[k] = switch (r.nextInt(4)) {
            case 0 -> extreme;
            case 1 -> face;
            case 2 -> extreme + r.nextDouble() * (face - extreme);
            default -> side > 0 ? Math.nextUp((float) extreme) : Math.nextDown((float) extreme);
        };
        if (r.nextBoolean())
            target[(k + 1 + r.nextInt(2)) % 3] += radius * tiny(r);
        final float[] ray = ray(r, target, grazing(r, k, tiny(r)), radius, r.nextBoolean(), k);
        return ray == null ? null : new Sphere(c[0], c[1], c[2], radius, ray);
    }

    /** A triangle and a ray grazing it; null where the ray would leave float range. */
    private static Triangle triangle(final SplittableRandom r) {
        final double scale = scale(r);
        final double[] at = { offset(r, scale), offset(r, scale), offset(r, scale) };
        final float[] v = new float[9];
        for (int i = 0; i < 9; i++)
            v[i] = (float) (at[i % 3] + scale * r.nextDouble(-1, 1));
        // Flat in an axis plane now and then (a flat box), or with an edge along an axis.
        final int k = r.nextInt(3);
        if (r.nextInt(3) == 0)
            v[k + 3] = v[k + 6] = v[k];
        else if (r.nextInt(3) == 0)
            v[3 + (k + 1) % 3] = v[(k + 1) % 3];
        // Sometimes with a vertex's coordinate on axis k exactly 0 and the others beyond it, one side.
        if (r.nextInt(8) == 0) {
            v[k] = 0;
            for (int i = k + 3; i < 9; i += 3)
                v[i] = Math.abs(v[i]);
        }
        // A vertex, or a point of an edge.
        final int p = 3 * r.nextInt(3), q = (p + 3) % 9;
        final double f = r.nextInt(3) == 0 ? 0 : r.nextDouble();
        final double[] target = new double[3];
        for (int axis = 0; axis < 3; axis++)
            target[axis] = v[p + axis] + f * (v[q + axis] - v[p + axis]);
        final double[] d = r.nextBoolean() ? grazing(r, k, tiny(r)) : inPlane(r, v);
        final float[] ray = ray(r, target, d, scale, r.nextBoolean(), k);
        return ray == null ? null : new Triangle(v, ray);
    }

    /** A size of 10⁻³⁰ … 10³⁰. */
    private static double scale(final SplittableRandom r) {
        return Math.pow(10, r.nextInt(-30, 31));
    }

    /** Where a shape of that size sits on one axis: at the origin, near it, or up to 10¹⁰ sizes away. */
    private static double offset(final SplittableRandom r, final double scale) {
        return switch (r.nextInt(3)) {
            case 0 -> 0;
            case 1 -> scale * r.nextDouble(-2, 2);
            // Within float range: at most 10³⁷.
            default -> (r.nextBoolean() ? 1 : -1) * scale * Math.pow(10, r.nextDouble(0, Math.min(10, 37 - Math.log10(scale))));
        };
    }

    /** A direction with component k of the given size relative to the others, sometimes along one axis. */
    private static double[] grazing(final SplittableRandom r, final int k, final double along) {
        final double[] d = new double[3];
        for (int axis = 0; axis < 3; axis++)
            d[axis] = axis == k ? along : r.nextDouble(-1, 1);
        if (r.nextInt(3) == 0)
            d[(k + 1) % 3] = 0;
        return d;
    }

    /** A direction nearly in the triangle's plane: an edge's, turned in the plane, tilted off it a little. */
    private static double[] inPlane(final SplittableRandom r, final float[] v) {
        final double[] u = new double[3], w = new double[3];
        for (int axis = 0; axis < 3; axis++) {
            u[axis] = (double) v[3 + axis] - v[axis];
            w[axis] = (double) v[6 + axis] - v[axis];
        }
        final double[] normal = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
        final double nn = Math.sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
        final double uu = Math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        final double tilt = tiny(r), turn = r.nextDouble(-1, 1);
        final double[] d = new double[3];
        for (int axis = 0; axis < 3; axis++)
            d[axis] = u[axis] / uu + turn * w[axis] / uu + tilt * normal[axis] / nn;
        return d;
    }

    /** A small relative size: 0, or 10⁻³⁷ … 10⁻³ of either sign. */
    private static double tiny(final SplittableRandom r) {
        return r.nextInt(3) == 0 ? 0 : (r.nextBoolean() ? 1 : -1) * Math.pow(10, -r.nextDouble(3, 37));
    }

    /**
     * The ray towards target along d (normalised to float) from some way back; in the plane of the
     * box face across axis face if asked and the ray runs along it; null where it leaves float range.
     */
    private static float[] ray(final SplittableRandom r, final double[] target, final double[] d, final double scale,
            final boolean inFacePlane, final int face) {
        final double n = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(n > 0))
            return null;
        final float[] ray = new float[6];
        final double back = Math.max(scale, 1e-3) * Math.pow(10, r.nextDouble(0, 4));
        for (int axis = 0; axis < 3; axis++) {
            ray[3 + axis] = (float) (d[axis] / n);
            ray[axis] = (float) (target[axis] - back * ray[3 + axis]);
        }
        if (inFacePlane && ray[3 + face] == 0)
            ray[face] = (float) target[face];
        for (final float f : ray)
            if (!Float.isFinite(f))
                return null;
        // A subnormal direction component has no float inverse: the box test takes such a ray as
        // parallel to that axis (docs/engine.md), the kernel does not.
        for (int axis = 3; axis < 6; axis++)
            if (ray[axis] != 0 && Math.abs(ray[axis]) < Float.MIN_NORMAL)
                return null;
        return ray;
    }
}
