package raytracer.math;

/** An immutable position (w = 1); it moves by a {@link Vec3}. */
public final class Point extends Vec4<Point, Vec3> {

    public static final Point ORIGIN = new Point(0, 0, 0);

    public Point(final float x, final float y, final float z) {
        super(x, y, z, 1);
    }

    @Override
    protected Point create(final float x, final float y, final float z, final float w) {
        return new Point(x, y, z);
    }

    /** The vector from p to this point. */
    public final Vec3 sub(final Point p) {
        return new Vec3(x - p.x, y - p.y, z - p.z);
    }

    @Override
    public String toString() {
        return String.format("[%f %f %f]", x, y, z);
    }
}
