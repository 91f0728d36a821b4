package raytracer.math;

/** An immutable direction or displacement (w = 0). */
public final class Vec3 extends Vec4<Vec3, Vec3> {

    public static final Vec3 ZERO = new Vec3(0, 0, 0);
    public static final Vec3 INF = new Vec3(Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY,
            Float.POSITIVE_INFINITY);
    public static final Vec3 X = new Vec3(1, 0, 0);
    public static final Vec3 Y = new Vec3(0, 1, 0);
    public static final Vec3 Z = new Vec3(0, 0, 1);

    public Vec3(final float x, final float y, final float z) {
        super(x, y, z, 0);
    }

    @Override
    protected Vec3 create(final float x, final float y, final float z, final float w) {
        return new Vec3(x, y, z);
    }

    public final Vec3 cross(final Vec3 b) {
        return new Vec3(y * b.z - z * b.y, z * b.x - x * b.z, x * b.y - y * b.x);
    }

    /** The squared length. */
    public final float sdot() {
        return x * x + y * y + z * z;
    }

    public final float norm() {
        final float s = sdot();
        return s == 1 ? 1 : (float) Math.sqrt(s);
    }

    /** This vector scaled by 1/length, rounded as the course rounds it (its pictures depend on it). */
    public final Vec3 normalized() {
        return scale(1 / norm());
    }

    /** The cosine of the angle between this and a: dot(a) / (norm() · a.norm()), in float as the course has it. */
    public final float angle(final Vec3 a) {
        return dot(a) / (norm() * a.norm());
    }

    /** Mirrors this direction at the plane with unit normal n: this − 2(this·n)n. */
    public final Vec3 reflect(final Vec3 n) {
        return sub(n.scale(2 * dot(n)));
    }

    @Override
    public String toString() {
        return String.format("[%f %f %f]", x, y, z);
    }
}
