package raytracer.geom;

import raytracer.kernel.ShapeBounds;
import raytracer.math.Point;

/**
 * The boxes of the project's own shapes as course boxes: those of {@link ShapeBounds}, which every
 * search of the project tests, so that a box never loses a surface the shape's own test would hit.
 */
final class ShapeBoxes {

    private ShapeBoxes() {
    }

    static BBox sphere(final Point c, final float r) {
        final float[] b = new float[6];
        ShapeBounds.sphere(c.x(), c.y(), c.z(), r, b, 0);
        return box(b);
    }

    static BBox triangle(final Point a, final Point b, final Point c) {
        final float[] box = new float[6];
        ShapeBounds.triangle(new float[] { a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z() }, 0, box, 0);
        return box(box);
    }

    private static BBox box(final float[] b) {
        return BBox.create(new Point(b[0], b[1], b[2]), new Point(b[3], b[4], b[5]));
    }
}
