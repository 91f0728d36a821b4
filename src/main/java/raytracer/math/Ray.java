package raytracer.math;

/** An immutable ray: a base point and a unit direction, with the direction's inverse precomputed. */
public class Ray {

    private final Point base;
    private final Vec3 dir;
    /** Made on first use: many rays never need it (a compiled scene inverts the floats itself). */
    private Vec3 invDir;

    /** Creates a ray; {@code dir} must be a unit vector, as the hit distances are lengths along it. */
    public Ray(final Point base, final Vec3 dir) {
        this.base = base;
        this.dir = dir;
    }

    public final Vec3 dir() {
        return dir;
    }

    public final Point base() {
        return base;
    }

    /**
     * The component-wise inverse of the direction, for slab tests. Computed once; threads that race
     * to compute it compute the same immutable value.
     */
    public final Vec3 invDir() {
        Vec3 inv = invDir;
        if (inv == null)
            invDir = inv = dir.inv();
        return inv;
    }

    /** base + t·dir */
    public final Point eval(final float t) {
        return base.combine(t, dir);
    }

    /** The ray from p in this ray's direction mirrored at the unit normal n. */
    public final Ray reflect(final Point p, final Vec3 n) {
        return new Ray(p, dir.reflect(n));
    }

    @Override
    public final int hashCode() {
        return base.hashCode() ^ dir.hashCode();
    }

    @Override
    public final boolean equals(final Object obj) {
        if (!(obj instanceof Ray))
            return false;
        final Ray o = (Ray) obj;
        return base.equals(o.base) && dir.equals(o.dir);
    }

    @Override
    public String toString() {
        return "Ray[" + base + " -> " + dir + "]";
    }
}
