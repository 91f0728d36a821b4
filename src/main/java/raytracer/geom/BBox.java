package raytracer.geom;

import raytracer.core.Hit;
import raytracer.kernel.BoxKernel;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/** An immutable axis-aligned bounding box, given by its minimum and maximum corners. */
public class BBox {

    /** The box containing everything. */
    public static final BBox INF = new BBox(Point.ORIGIN.sub(Vec3.INF), Point.ORIGIN.add(Vec3.INF));

    /** The box containing nothing: min +∞, max −∞, so that surrounding it with a box gives that box. */
    public static final BBox EMPTY = new BBox(Point.ORIGIN.add(Vec3.INF), Point.ORIGIN.sub(Vec3.INF));

    public static final int MIN = 0;
    public static final int MAX = 1;

    private final Point min, max;
    /** min and max as the slab test reads them. */
    private final float[] slabs;

    private BBox(final Point min, final Point max) {
        this.min = min;
        this.max = max;
        this.slabs = new float[] { min.x(), min.y(), min.z(), max.x(), max.y(), max.z() };
    }

    /** The smallest box containing the two points (any two opposite corners). */
    public static BBox create(final Point a, final Point b) {
        return new BBox(a.min(b), a.max(b));
    }

    /** The smallest box containing both boxes. */
    public static BBox surround(final BBox a, final BBox b) {
        return new BBox(a.min.min(b.min), a.max.max(b.max));
    }

    /**
     * Whether the boxes overlap with some volume, strictly, as the course's test says: boxes that only
     * touch do not, and neither does a flat box (an axis-aligned triangle's), not even with itself.
     */
    public final boolean intersects(final BBox b) {
        for (int i = 0; i < 3; i++)
            if (!(min.get(i) < b.max.get(i) && b.min.get(i) < max.get(i)))
                return false;
        return true;
    }

    public final Point getMin() {
        return min;
    }

    public final Point getMax() {
        return max;
    }


    /**
     * Whether the ray passes through the box for some distance in [tmin, tmax]. The test is
     * conservative (see {@link BoxKernel}): it may report a box a hair too often, never too rarely.
     *
     * @return {@link Hit.Yes#get()} or {@link Hit.No#get()}
     */
    public Hit hit(final Ray ray, final float tmin, final float tmax) {
        final Point o = ray.base();
        final Vec3 inv = ray.invDir();
        final float ix = inv.x(), iy = inv.y(), iz = inv.z();
        return BoxKernel.hits(slabs, 0, ix < 0 ? 3 : 0, iy < 0 ? 4 : 1, iz < 0 ? 5 : 2, o.x(), o.y(), o.z(), ix, iy, iz,
                tmin, tmax) ? Hit.Yes.get() : Hit.No.get();
    }

    /** The course's hash: the corners' hashes and a constant combined by exclusive or. */
    @Override
    public final int hashCode() {
        return 0xf6a2810d ^ min.hashCode() ^ max.hashCode();
    }

    /** Equal corners, compared as points are (within EPS; so, as in the course, INF is not equal to itself). */
    @Override
    public final boolean equals(final Object obj) {
        if (!(obj instanceof BBox))
            return false;
        final BBox o = (BBox) obj;
        return o.min.equals(min) && o.max.equals(max);
    }

    /** The corners as the course prints them: "[min]-[max]". */
    @Override
    public String toString() {
        return String.format("%s-%s", min, max);
    }
}
