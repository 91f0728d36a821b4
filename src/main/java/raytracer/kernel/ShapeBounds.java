package raytracer.kernel;

/**
 * The box of each bounded kind of shape, the one every search of the project tests or bins it by
 * (the course classes' {@code bbox()}, the engine's tree and its bins): it holds every point at
 * which the shape's kernel can report a hit, so a shape whose kernel would hit a ray is never lost
 * to its box, and all searches meet the same shapes.
 *
 * <p>A triangle's box is its vertices' smallest and largest coordinates: float values themselves, so
 * nothing is rounded, and its kernel decides as its exact edges say. A sphere's is c ± r rounded
 * outwards to float: c ± r itself where that is a float (the course's box, which its tests of a BVH
 * split hold to the bit), else the next float out. Rounded to nearest, c + r can fall inside the
 * sphere by half an ulp, and a ray through that cap is hit by the kernel and missed by the box
 * (100,000 from the origin that is a cap 0.004 deep). The kernel decides in double, and no rounding
 * of its puts a hit outside this box ({@link SphereKernel}: a ray that only touches the sphere
 * misses). Planes are unbounded: their box is everything.
 *
 * <p>Boxes are six floats, min x, y, z, max x, y, z, as {@link BoxKernel} reads them.
 */
public final class ShapeBounds {

    private ShapeBounds() {
    }

    /**
     * The box of the triangle whose vertices are v[i..i+8], into box[at..at+5]. The vertices are
     * compared as the course's {@code Point.min} and {@code max} compare them, the first vertex's
     * coordinate replaced only by a strictly smaller (larger) one, so that this is the box the
     * course's triangle has, to the sign of a zero.
     */
    public static void triangle(final float[] v, final int i, final float[] box, final int at) {
        for (int axis = 0; axis < 3; axis++) {
            final float p = v[i + axis], q = v[i + 3 + axis], r = v[i + 6 + axis];
            float lo = p, hi = p;
            if (q < lo)
                lo = q;
            if (r < lo)
                lo = r;
            if (q > hi)
                hi = q;
            if (r > hi)
                hi = r;
            box[at + axis] = lo;
            box[at + 3 + axis] = hi;
        }
    }

    /** The box of the sphere with centre c and radius r, into box[at..at+5]. */
    public static void sphere(final float cx, final float cy, final float cz, final float r, final float[] box,
            final int at) {
        sphereAxis(cx, r, box, at);
        sphereAxis(cy, r, box, at + 1);
        sphereAxis(cz, r, box, at + 2);
    }

    /**
     * One axis of a sphere's box, the centre's coordinate there c, into box[at] and box[at + 3]: the
     * floats nearest to c − r and c + r on their outer sides. c ± r is exact in double only where c
     * and r are of similar size; each is taken as a rounded sum and its error (Knuth's two-sum).
     */
    private static void sphereAxis(final float c, final float r, final float[] box, final int at) {
        final double low = (double) c - r, high = (double) c + r;
        box[at] = down(low, twoSumError(c, -(double) r, low));
        box[at + 3] = up(high, twoSumError(c, r, high));
    }

    /** What the rounded sum s of a and b lacks: a + b = s + the result, exactly. */
    private static double twoSumError(final double a, final double b, final double s) {
        final double bv = s - a;
        return (a - (s - bv)) + (b - bv);
    }

    /** The largest float at most s + e (s a double, e its small remainder; f − s is exact, f being s rounded). */
    private static float down(final double s, final double e) {
        final float f = (float) s;
        return f - s > e ? Math.nextDown(f) : f;
    }

    /** The smallest float at least s + e. */
    private static float up(final double s, final double e) {
        final float f = (float) s;
        return f - s < e ? Math.nextUp(f) : f;
    }
}
