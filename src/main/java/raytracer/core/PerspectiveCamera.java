package raytracer.core;

import raytracer.math.ONB;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.provenance.Own;

/**
 * A pinhole camera at pos looking along gaze, with an image plane of the given width and height at
 * the given distance.
 *
 * <p>Ray directions are computed as the course computes them (the image plane's point minus the
 * camera position, in float) but in coordinates centred on the point the camera looks at (pos +
 * gaze). Far from the world origin, world coordinates would round away a good part of a pixel;
 * centred coordinates keep the magnitudes of the camera's own distances, so a scene renders the same
 * wherever it is placed. A camera looking at the origin, as the course's does, computes exactly the
 * course's rays.
 */
public class PerspectiveCamera implements Camera, Own {

    private final Point pos;
    /** The camera position and the image plane's top-left corner, relative to the look-at point. */
    private final Point centredPos, centredCorner;
    private final Vec3 across, down;

    public PerspectiveCamera(final Point pos, final Point lookAt, final Vec3 up, final float distance,
            final float width, final float height) {
        this(pos, lookAt, lookAt.sub(pos), up, distance, width, height);
    }

    public PerspectiveCamera(final Point pos, final Vec3 gaze, final Vec3 up, final float distance,
            final float width, final float height) {
        this(pos, pos.add(gaze), gaze, up, distance, width, height);
    }

    private PerspectiveCamera(final Point pos, final Point centre, final Vec3 gaze, final Vec3 up,
            final float distance, final float width, final float height) {
        // w points back to the viewer and v down the image, so (0, 0) is the top-left corner.
        final ONB basis = ONB.fromWV(gaze.neg(), up.neg());
        this.pos = pos;
        this.centredPos = Point.ORIGIN.add(pos.sub(centre));
        this.centredCorner = centredPos.add(basis.combine(-width / 2, -height / 2, -distance));
        this.across = basis.u().scale(width);
        this.down = basis.v().scale(height);
    }

    /** Where the rays start. */
    public Point position() {
        return pos;
    }

    /**
     * The numbers {@link #cast} computes with, for renderers that cast rays themselves: the position
     * and the image plane's top-left corner relative to the look-at point, then the across and down
     * vectors (12 floats).
     */
    public float[] frame() {
        return new float[] { centredPos.x(), centredPos.y(), centredPos.z(), centredCorner.x(), centredCorner.y(),
                centredCorner.z(), across.x(), across.y(), across.z(), down.x(), down.y(), down.z() };
    }

    /** corner + x·across + y·down − pos, normalised: the course's operations, in the same order. */
    @Override
    public Ray cast(final float x, final float y) {
        final float px = centredCorner.x() + x * across.x() + y * down.x() - centredPos.x();
        final float py = centredCorner.y() + x * across.y() + y * down.y() - centredPos.y();
        final float pz = centredCorner.z() + x * across.z() + y * down.z() - centredPos.z();
        return new Ray(pos, new Vec3(px, py, pz).normalized());
    }
}
