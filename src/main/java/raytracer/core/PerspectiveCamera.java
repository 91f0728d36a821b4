package raytracer.core;

import raytracer.math.ONB;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * A pinhole camera at pos looking along gaze, with an image plane of the given width and height at
 * the given distance.
 */
public class PerspectiveCamera implements Camera {

    private final Point pos, corner;
    private final Vec3 across, down;

    public PerspectiveCamera(final Point pos, final Point lookAt, final Vec3 up, final float distance,
            final float width, final float height) {
        this(pos, lookAt.sub(pos), up, distance, width, height);
    }

    public PerspectiveCamera(final Point pos, final Vec3 gaze, final Vec3 up, final float distance,
            final float width, final float height) {
        // w points back to the viewer and v down the image, so (0, 0) is the top-left corner.
        final ONB basis = ONB.fromWV(gaze.neg(), up.neg());
        this.pos = pos;
        this.corner = pos.add(basis.combine(-width / 2, -height / 2, -distance));
        this.across = basis.u().scale(width);
        this.down = basis.v().scale(height);
    }

    @Override
    public Ray cast(final float x, final float y) {
        final Point pixel = corner.combine(x, across).combine(y, down);
        return new Ray(pos, pixel.sub(pos).normalized());
    }
}
