package raytracer.geom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.def.LazyHitTest;
import raytracer.kernel.TriangleKernel;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/**
 * A triangle with vertices a, b, c. Its normal is ((c − a) × (b − a)) normalised, and the texture
 * coordinates of a hit are its barycentric weights (s, t) of b and c.
 *
 * <p>Its hits behave as the course's: a ray that enters the box gets a {@link LazyHitTest} that
 * runs the test when {@code hits()} is first asked (a miss too: its distance is then 0); a hit needs
 * a distance of at least {@code Constants.EPS}, and {@link #hit} compares its barycentric weight t
 * (of c), not its distance, with [tmin, tmax], as the course's does (a student's BVH relies on
 * what that gives); {@code getPoint()} is the ray's point lifted 10<sup>−4</sup> along the normal
 * ({@link FloatError#coursePoint}). The project's own searches ask {@link #hitWithin}, which compares
 * the distance. The test itself is the project's watertight one (see docs/course-compat.md).
 */
class Triangle extends BBoxedPrimitive implements FlatPrimitive {

    private final Point a;
    private final Vec3 u, v;
    private final Vec3 normal;
    /** a, b, c packed as the kernel reads them. */
    private final float[] vertices;

    public Triangle(final Point a, final Point b, final Point c) {
        super(ShapeBoxes.triangle(a, b, c));
        this.a = a;
        this.u = b.sub(a);
        this.v = c.sub(a);
        this.vertices = new float[] { a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z() };
        this.normal = TriangleHit.normal(vertices, 0, 3, 6);
    }

    @Override
    public Hit hitTest(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return new Test(ray, obj, tmin, tmax, false);
    }

    @Override
    public Hit hitWithin(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        return bbox().hit(ray, tmin, tmax).hits() ? new Test(ray, obj, tmin, tmax, true) : Hit.No.get();
    }

    @Override
    public void flatten(final GeometrySink sink) {
        sink.triangle(vertices[0], vertices[1], vertices[2], vertices[3], vertices[4], vertices[5], vertices[6],
                vertices[7], vertices[8]);
    }

    @Override
    public Hit hitAt(final Ray ray, final Obj obj, final int part, final float t, final float u, final float v) {
        return new Test(ray, obj, new TriangleHit(ray, obj, t, u, v, vertices, 0, 3, 6, normal));
    }

    /**
     * The course's lazy triangle hit. Until a hit is found (and for a miss) it answers as the course's
     * does with distance and weights 0; once found, the project's hit record answers.
     */
    private final class Test extends LazyHitTest {
        private final Ray ray;
        private final float tmin, tmax;
        /** Whether [tmin, tmax] bounds the distance (the project's searches) or the weight t (the course's). */
        private final boolean byDistance;
        private TriangleHit found;
        private Point missPoint;

        Test(final Ray ray, final Obj obj, final float tmin, final float tmax, final boolean byDistance) {
            super(obj);
            this.ray = ray;
            this.tmin = tmin;
            this.tmax = tmax;
            this.byDistance = byDistance;
        }

        /** A test already decided: the hit the engine found. */
        Test(final Ray ray, final Obj obj, final TriangleHit found) {
            this(ray, obj, 0, 0, true);
            this.found = found;
        }

        @Override
        protected boolean calculateHit() {
            if (found != null)
                return true;
            final Point o = ray.base();
            final Vec3 d = ray.dir();
            final float[] out = new float[3];
            if (!TriangleKernel.intersect(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), vertices, 0,
                    FloatError.hitTmin(byDistance ? tmin : 0), byDistance ? tmax : Float.POSITIVE_INFINITY, out))
                return false;
            // The course's test: "if (t < tmin || t > tmax) return false", t the weight of c.
            if (!byDistance && (out[TriangleKernel.V] < tmin || out[TriangleKernel.V] > tmax))
                return false;
            found = new TriangleHit(ray, get(), out[TriangleKernel.T], out[TriangleKernel.U], out[TriangleKernel.V],
                    vertices, 0, 3, 6, normal);
            return true;
        }

        /** The record to answer from; null before a hit is found, and for a miss. */
        private TriangleHit record() {
            return hits() ? found : null;
        }

        @Override
        public float getParameter() {
            return found == null ? 0 : found.getParameter();
        }

        @Override
        public Point getPoint() {
            if (found != null)
                return found.getPoint();
            if (missPoint == null)
                missPoint = FloatError.coursePoint(ray, 0, normal);
            return missPoint;
        }

        @Override
        public Vec3 getNormal() {
            return normal;
        }

        @Override
        public Vec2 getUV() {
            return found == null ? new Vec2(0, 0) : found.getUV();
        }

        @Override
        public Point getSurfacePoint() {
            final TriangleHit h = record();
            return h == null ? getPoint() : h.getSurfacePoint();
        }

        @Override
        public Vec3 getPointError() {
            final TriangleHit h = record();
            return h == null ? FloatError.assumedError(getPoint()) : h.getPointError();
        }

        @Override
        public String toString() {
            return found == null ? "triangle hit (not found)" : "triangle hit at " + found.getParameter();
        }
    }

    /** The course's hash: the first vertex's and the two edge vectors' hashes combined by exclusive or. */
    @Override
    public int hashCode() {
        return a.hashCode() ^ u.hashCode() ^ v.hashCode();
    }

    @Override
    public boolean equals(final Object other) {
        if (!(other instanceof Triangle))
            return false;
        final Triangle o = (Triangle) other;
        return o.a.equals(a) && o.u.equals(u) && o.v.equals(v);
    }

    @Override
    public String toString() {
        return "Triangle[" + a + ", " + a.add(u) + ", " + a.add(v) + "]";
    }
}
