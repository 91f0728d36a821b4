package raytracer.math;

/**
 * An immutable basis (u, v, w) of perpendicular axes. Each factory takes one or two directions; the
 * first is kept (normalised), the second only fixes the orientation of the other two axes, which are
 * unit vectors too except in fromU, fromV and fromW (see {@link #perpendicular}).
 */
public class ONB {

    /**
     * Below this squared length, the cross product with the X axis is too short to give a stable
     * perpendicular, and the Y axis is used instead (the course's threshold).
     */
    private static final float PARALLEL_SDOT = 0.01f;

    private final Vec3 u, v, w;

    private ONB(final Vec3 u, final Vec3 v, final Vec3 w) {
        this.u = u;
        this.v = v;
        this.w = w;
    }

    public final Vec3 u() {
        return u;
    }

    public final Vec3 v() {
        return v;
    }

    public final Vec3 w() {
        return w;
    }

    /**
     * A vector perpendicular to the unit vector a: a × X, or a × Y when a is nearly along X. As in the
     * course it is not normalised, so fromU, fromV and fromW give unit axes only where a is
     * perpendicular to X (or to Y): elsewhere the second axis is |a × X| long and the third as long.
     */
    private static Vec3 perpendicular(final Vec3 a) {
        final Vec3 p = a.cross(Vec3.X);
        return p.sdot() < PARALLEL_SDOT ? a.cross(Vec3.Y) : p;
    }

    public static ONB fromU(final Vec3 u) {
        final Vec3 nu = u.normalized();
        final Vec3 v = perpendicular(nu);
        return new ONB(nu, v, nu.cross(v));
    }

    public static ONB fromV(final Vec3 v) {
        final Vec3 nv = v.normalized();
        final Vec3 u = perpendicular(nv);
        return new ONB(u, nv, u.cross(nv));
    }

    public static ONB fromW(final Vec3 w) {
        final Vec3 nw = w.normalized();
        final Vec3 u = perpendicular(nw);
        return new ONB(u, nw.cross(u), nw);
    }

    public static ONB fromUV(final Vec3 u, final Vec3 v) {
        final Vec3 nu = u.normalized();
        final Vec3 w = nu.cross(v).normalized();
        return new ONB(nu, w.cross(nu), w);
    }

    public static ONB fromVU(final Vec3 v, final Vec3 u) {
        final Vec3 nv = v.normalized();
        final Vec3 w = u.cross(nv).normalized();
        return new ONB(nv.cross(w), nv, w);
    }

    public static ONB fromUW(final Vec3 u, final Vec3 w) {
        final Vec3 nu = u.normalized();
        final Vec3 v = w.cross(nu).normalized();
        return new ONB(nu, v, nu.cross(v));
    }

    public static ONB fromWU(final Vec3 w, final Vec3 u) {
        final Vec3 nw = w.normalized();
        final Vec3 v = nw.cross(u).normalized();
        return new ONB(v.cross(nw), v, nw);
    }

    public static ONB fromVW(final Vec3 v, final Vec3 w) {
        final Vec3 nv = v.normalized();
        final Vec3 u = nv.cross(w).normalized();
        return new ONB(u, nv, u.cross(nv));
    }

    public static ONB fromWV(final Vec3 w, final Vec3 v) {
        final Vec3 nw = w.normalized();
        final Vec3 u = v.cross(nw).normalized();
        return new ONB(u, nw.cross(u), nw);
    }

    /** r·u + s·v + t·w */
    public final Vec3 combine(final float r, final float s, final float t) {
        return u.scale(r).combine(s, v).combine(t, w);
    }

    @Override
    public final int hashCode() {
        return u.hashCode() ^ v.hashCode() ^ w.hashCode();
    }

    @Override
    public final boolean equals(final Object obj) {
        if (!(obj instanceof ONB))
            return false;
        final ONB o = (ONB) obj;
        return u.equals(o.u) && v.equals(o.v) && w.equals(o.w);
    }

    @Override
    public String toString() {
        return "ONB[u=" + u + ", v=" + v + ", w=" + w + "]";
    }
}
