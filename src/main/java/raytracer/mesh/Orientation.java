package raytracer.mesh;

import java.util.List;
import java.util.Locale;

/**
 * Turning a model upright: rotations as 3 × 3 matrices row by row (for
 * {@link TriangleMesh#transformed(double[], float, float, float)}), the exact quarter turns that
 * make one of the model's axes its up (+y, the course scene's up), and a guess at which axis a
 * model's file means as up.
 */
public final class Orientation {

    /** The axes a model's up may be, as the command line names them. */
    public static final List<String> AXES = List.of("x", "y", "z", "-x", "-y", "-z");
    /** The axes for messages: "x, y, z, -x, -y or -z". */
    public static final String AXIS_NAMES = String.join(", ", AXES.subList(0, AXES.size() - 1)) + " or "
            + AXES.get(AXES.size() - 1);

    /** The identity: no turn at all. */
    public static final double[] NONE = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

    private Orientation() {
    }

    /** The rotation about x, then y, then z by the angles in degrees, row by row (Rz · Ry · Rx). */
    public static double[] rotation(final double xDegrees, final double yDegrees, final double zDegrees) {
        final double a = Math.toRadians(xDegrees), b = Math.toRadians(yDegrees), c = Math.toRadians(zDegrees);
        final double ca = Math.cos(a), sa = Math.sin(a), cb = Math.cos(b), sb = Math.sin(b), cc = Math.cos(c),
                sc = Math.sin(c);
        return new double[] { cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa, sc * cb, sc * sb * sa + cc * ca,
                sc * sb * ca - cc * sa, -sb, cb * sa, cb * ca };
    }

    /**
     * The quarter or half turn, in exact numbers, that points the model's axis (one of {@link #AXES},
     * or +x, +y, +z) up, along +y: a z-up model turned about x by −90° (as a scene file's
     * {@code rotate: [-90, 0, 0]}), an x-up one about z by 90°, an upside-down one about x by 180°.
     *
     * @throws IllegalArgumentException for another name
     */
    public static double[] up(final String axis) {
        switch (axis.toLowerCase(Locale.ROOT)) {
            case "x":
            case "+x":
                return new double[] { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
            case "-x":
                return new double[] { 0, 1, 0, -1, 0, 0, 0, 0, 1 };
            case "y":
            case "+y":
                return NONE.clone();
            case "-y":
                return new double[] { 1, 0, 0, 0, -1, 0, 0, 0, -1 };
            case "z":
            case "+z":
                return new double[] { 1, 0, 0, 0, 0, 1, 0, -1, 0 };
            case "-z":
                return new double[] { 1, 0, 0, 0, 0, -1, 0, 1, 0 };
            default:
                throw new IllegalArgumentException("'" + axis + "' is no axis: " + AXIS_NAMES);
        }
    }

    /** The matrix product a · b: b applied first. */
    public static double[] times(final double[] a, final double[] b) {
        final double[] p = new double[9];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                p[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
        return p;
    }

    /** A guess at a model's up axis, and what it was guessed from. */
    public record Guess(String axis, String reason) {
    }

    /** The faces a base may be: each axis's lowest and highest side. */
    private static final String[] SIDES = { "-x", "x", "-y", "y", "-z", "z" };

    /**
     * Which axis the model's file means as up, guessed: a model standing on something flat (feet, a
     * pedestal, a base) has most of the area that lies flat on one side of its box on its bottom, so
     * up is away from that side; without such a side, y, the convention most OBJ files follow.
     */
    public static Guess guessUp(final TriangleMesh mesh) {
        final float[] box = mesh.bounds();
        final double side = Math.max(box[3] - box[0], Math.max(box[4] - box[1], box[5] - box[2]));
        final double slab = side * 0.005;
        final double[] flat = new double[6];
        double total = 0;
        for (int t = 0; t < mesh.triangleCount(); t++) {
            final double area = area(mesh, t);
            total += area;
            for (int k = 0; k < 3; k++)
                for (int end = 0; end < 2; end++)
                    if (allWithin(mesh, t, k, end == 0 ? box[k] : box[3 + k], slab))
                        flat[2 * k + end] += area;
        }
        int best = 2;
        for (int f = 0; f < 6; f++)
            if (flat[f] > flat[best] * 1.1)
                best = f;
        if (!(total > 0) || flat[best] < 0.01 * total)
            return new Guess("y", "no side of its box is flat enough to stand on; y is what most OBJ files mean");
        // Standing on its lowest side of an axis is up along it; on its highest, up against it.
        final String base = SIDES[best];
        final String up = best % 2 == 0 ? base.substring(1) : "-" + base;
        return new Guess(up, String.format(Locale.ROOT, "it stands on a flat base at its %s %s (%.0f %% of its area)",
                best % 2 == 0 ? "lowest" : "highest", base.replace("-", ""), 100 * flat[best] / total));
    }

    private static boolean allWithin(final TriangleMesh mesh, final int t, final int k, final double at,
            final double slab) {
        for (int c = 0; c < 3; c++)
            if (!(Math.abs(mesh.coordinate(mesh.corner(t, c), k) - at) <= slab))
                return false;
        return true;
    }

    private static double area(final TriangleMesh mesh, final int t) {
        final int a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
        final double[] u = new double[3], w = new double[3];
        for (int k = 0; k < 3; k++) {
            u[k] = (double) mesh.coordinate(b, k) - mesh.coordinate(a, k);
            w[k] = (double) mesh.coordinate(c, k) - mesh.coordinate(a, k);
        }
        final double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
        return Math.sqrt(x * x + y * y + z * z) / 2;
    }
}
