package raytracer.check.course;

import static raytracer.check.course.BehaviourChecks.INF;
import static raytracer.check.course.BehaviourChecks.gray;

import java.util.SplittableRandom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.def.StandardObj;
import raytracer.geom.BBox;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.geom.Util;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;

/**
 * The course's shapes case by case: where a plane, sphere or triangle hit counts, its distance,
 * normal and texture coordinates, equality of the values, and GeomFactory's arguments.
 */
final class GeometryChecks {

    private GeometryChecks() {
    }

    private static Hit hit(final Primitive p, final Ray ray, final float tmin, final float tmax) {
        return p.hit(ray, new StandardObj(p, gray()), tmin, tmax);
    }

    /** A hit for a ray whose hit lies at distance t, at that distance. */
    private static void hitAt(final Tally tally, final String what, final Primitive p, final Ray ray, final float t) {
        final Hit h = hit(p, ray, 0, INF);
        tally.that(h.hits(), what + ": no hit at t = " + t);
        if (h.hits())
            tally.near(t, h.getParameter(), 1e-4 * t, what + ": distance");
    }

    /** Hits and misses at the edges of [tmin, tmax] for a ray whose hit lies at distance t. */
    private static void intervalEdges(final Tally tally, final String what, final Primitive p, final Ray ray,
            final float t) {
        tally.that(!hit(p, ray, 0, t * 0.999f).hits(), what + ": hit although tmax = " + t * 0.999f + " < " + t);
        tally.that(!hit(p, ray, t * 1.001f, INF).hits(), what + ": hit although tmin = " + t * 1.001f + " > " + t);
        tally.that(hit(p, ray, t * 0.999f, t * 1.001f).hits(), what + ": no hit in [0.999 t, 1.001 t]");
    }

    /** The range [tmin, tmax] honoured by planes and spheres, and the sphere's far root not taken past tmin. */
    static Verdict ranges() {
        final Tally tally = new Tally();
        intervalEdges(tally, "plane from above", GeomFactory.createPlane(Vec3.Y, Point.ORIGIN),
                new Ray(new Point(0.3f, 5, 0.2f), Vec3.Y.neg()), 5);
        final Primitive sphere = GeomFactory.createSphere(new Point(0, 0, 10), 2);
        intervalEdges(tally, "sphere", sphere, new Ray(Point.ORIGIN, Vec3.Z), 8);
        tally.that(!hit(sphere, new Ray(Point.ORIGIN, Vec3.Z), 9, INF).hits(),
                "tmin past the near root: the far root must not count (the nearer root only)");
        return tally.verdict();
    }

    static Verdict planeHits() {
        final Tally tally = new Tally();
        final Primitive plane = GeomFactory.createPlane(Vec3.Y, Point.ORIGIN);
        final Ray down = new Ray(new Point(0.3f, 5, 0.2f), Vec3.Y.neg());
        hitAt(tally, "plane from above", plane, down, 5);
        final Hit up = hit(plane, new Ray(new Point(0.3f, -5, 0.2f), Vec3.Y), 0, INF);
        tally.that(up.hits(), "a ray from below (along the normal) misses the plane: a plane is hit from both sides, "
                + "only a denominator of 0 (a parallel ray) means no hit");
        if (up.hits())
            tally.near(5, up.getParameter(), 5e-4, "plane from below: distance");
        final Obj obj = new StandardObj(plane, gray());
        final Hit h = plane.hit(down, obj, 0, INF);
        tally.that(h.hits() && h.get() == obj, "the hit does not report the object it was given");
        // On the plane, or lifted along the normal by 10^-4 as the course's Plane skeleton hands it out.
        tally.that(h.hits() && (h.getPoint().equals(new Point(0.3f, 0, 0.2f))
                || h.getPoint().equals(new Point(0.3f, 0.0001f, 0.2f))), "hit point " + (h.hits() ? h.getPoint() : null));
        tally.that(h.hits() && h.getNormal().equals(Vec3.Y), "normal from above " + (h.hits() ? h.getNormal() : null));
        tally.that(!hit(plane, new Ray(new Point(0, 1, 0), Vec3.X), 0, INF).hits(), "a parallel ray hits");
        tally.that(!hit(plane, new Ray(new Point(0, 5, 0), Vec3.Y), 0, INF).hits(), "a plane behind the ray is hit");
        final Primitive three = GeomFactory.createPlane(Point.ORIGIN, new Point(0, 0, 1), new Point(1, 0, 0));
        final Hit h3 = hit(three, down, 0, INF);
        tally.that(h3.hits() && Math.abs(h3.getNormal().dot(Vec3.Y)) > 1 - 1e-5,
                "three-point plane: the normal must be perpendicular to the plane, got " + (h3.hits() ? h3.getNormal() : null));
        return tally.verdict();
    }

    /**
     * The normal a plane's hit reports does not depend on the side the ray comes from; which way the
     * three-point plane's normal points, the course leaves open.
     */
    static Verdict planeNormalSide() {
        final Tally tally = new Tally();
        sameNormalBothSides(tally, "plane from a normal", GeomFactory.createPlane(Vec3.Y, Point.ORIGIN));
        sameNormalBothSides(tally, "three-point plane",
                GeomFactory.createPlane(Point.ORIGIN, new Point(0, 0, 1), new Point(1, 0, 0)));
        return tally.verdict();
    }

    private static void sameNormalBothSides(final Tally tally, final String what, final Primitive plane) {
        final Hit above = hit(plane, new Ray(new Point(0.3f, 5, 0.2f), Vec3.Y.neg()), 0, INF);
        final Hit below = hit(plane, new Ray(new Point(0.3f, -5, 0.2f), Vec3.Y), 0, INF);
        if (!above.hits() || !below.hits()) {
            tally.that(false, what + ": not hit from " + (above.hits() ? "below" : "above")
                    + ", so its normal cannot be compared (see plane-hits)");
            return;
        }
        tally.that(above.getNormal().equals(below.getNormal()), what + ": the normal is " + above.getNormal()
                + " from above but " + below.getNormal() + " from below; it is the plane's own, not turned towards the ray");
    }

    static Verdict planeUv() {
        final Tally tally = new Tally();
        final Vec3 n = new Vec3(0.3f, 1, -0.2f).normalized();
        final Point supp = new Point(1, 2, 3);
        final Primitive plane = GeomFactory.createPlane(n, supp);
        final SplittableRandom random = new SplittableRandom(11);
        for (int i = 0; i < 10; i++) {
            final Point o = supp.add(n.scale(5)).add(new Vec3((float) random.nextDouble(-3, 3), 0,
                    (float) random.nextDouble(-3, 3)));
            final Hit h = hit(plane, new Ray(o, n.neg()), 0, INF);
            tally.that(h.hits(), "no hit straight down onto the plane");
            if (h.hits()) {
                final Vec2 expected = Util.computePlaneUV(n, supp, h.getPoint());
                tally.that(expected.equals(h.getUV()), "UV " + h.getUV() + ", computePlaneUV gives " + expected);
            }
        }
        return tally.verdict();
    }

    static Verdict sphereHits() {
        final Tally tally = new Tally();
        final Primitive sphere = GeomFactory.createSphere(new Point(0, 0, 10), 2);
        hitAt(tally, "sphere", sphere, new Ray(Point.ORIGIN, Vec3.Z), 8);
        tally.that(!hit(sphere, new Ray(new Point(0, 0, 10), Vec3.Z), 0, INF).hits(), "a ray starting inside hits");
        tally.that(!hit(sphere, new Ray(Point.ORIGIN, Vec3.Z.neg()), 0, INF).hits(), "a sphere behind the ray is hit");
        tally.that(!hit(sphere, new Ray(new Point(2.01f, 0, 0), Vec3.Z), 0, INF).hits(), "a ray passing beside hits");
        tally.that(sphere.bbox().equals(BBox.create(new Point(-2, -2, 8), new Point(2, 2, 12))),
                "box " + sphere.bbox() + ", expected centre ± radius");
        return tally.verdict();
    }

    static Verdict sphereNormalUv() {
        final Tally tally = new Tally();
        final Point c = new Point(1, -2, 10);
        final Primitive sphere = GeomFactory.createSphere(c, 3);
        final SplittableRandom random = new SplittableRandom(12);
        for (int i = 0; i < 10; i++) {
            final Ray ray = new Ray(new Point((float) random.nextDouble(-1, 3), (float) random.nextDouble(-4, 0), 0),
                    Vec3.Z);
            final Hit h = hit(sphere, ray, 0, INF);
            tally.that(h.hits(), "no hit for " + ray.base() + " towards +z");
            if (!h.hits())
                continue;
            final Vec3 fromCentre = h.getPoint().sub(c), radial = fromCentre.normalized();
            tally.that(h.getNormal().equals(radial), "normal " + h.getNormal() + ", outward unit " + radial);
            tally.near(1, h.getNormal().norm(), 1e-5, "the normal's length");
            // The vector from the centre, as the course text says, or that vector normalised.
            final Vec2 raw = Util.computeSphereUV(fromCentre), unit = Util.computeSphereUV(radial);
            tally.that(raw.equals(h.getUV()) || unit.equals(h.getUV()), "UV " + h.getUV() + ", computeSphereUV gives "
                    + unit + " (of the unit vector from the centre) or " + raw + " (of the vector itself)");
        }
        return tally.verdict();
    }

    static Verdict triangleHits() {
        final Tally tally = new Tally();
        final Point a = new Point(0, 0, 2), b = new Point(4, 0, 2), c = new Point(0, 4, 2);
        final Primitive tri = GeomFactory.createTriangle(a, b, c);
        hitAt(tally, "triangle", tri, new Ray(new Point(1, 1, 0), Vec3.Z), 2);
        final Hit h = hit(tri, new Ray(new Point(1, 2, 0), Vec3.Z), 0, INF);
        tally.that(h.hits() && h.getNormal().equals(new Vec3(0, 0, -1)),
                "normal must be (c − a) × (b − a) normalised, (0, 0, -1)");
        tally.that(h.hits() && h.getUV().equals(new Vec2(0.25f, 0.5f)),
                "UV " + (h.hits() ? h.getUV() : null) + ", expected the barycentric (0.25, 0.5)");
        final Hit back = hit(tri, new Ray(new Point(1, 1, 5), Vec3.Z.neg()), 0, INF);
        tally.that(back.hits() && back.getNormal().equals(new Vec3(0, 0, -1)), "from behind: no hit or another normal");
        tally.that(!hit(tri, new Ray(new Point(3, 3, 0), Vec3.Z), 0, INF).hits(), "a ray beside the triangle hits");
        tally.that(!hit(tri, new Ray(new Point(1, 1, 0), Vec3.X), 0, INF).hits(), "a parallel ray hits");
        tally.that(hit(tri, new Ray(new Point(0, 0, 0), Vec3.Z), 0, INF).hits(), "a ray through a vertex misses");
        tally.that(hit(tri, new Ray(new Point(2, 2, 0), Vec3.Z), 0, INF).hits(), "a ray through an edge misses");
        return tally.verdict();
    }

    private static void equalPair(final Tally tally, final String what, final Object x, final Object y) {
        tally.that(x.equals(y), what + ": not equal");
        tally.that(x.hashCode() == y.hashCode(), what + ": equal but different hash codes");
    }

    static Verdict equalsHashCode() {
        final Tally tally = new Tally();
        final Point a = new Point(1, 2, 3), b = new Point(4, 0, 2), c = new Point(0, 4, -2);
        equalPair(tally, "two planes from the same normal and point",
                GeomFactory.createPlane(new Vec3(0, 2, 0), a), GeomFactory.createPlane(new Vec3(0, 2, 0), a));
        equalPair(tally, "two planes from the same three points", GeomFactory.createPlane(a, b, c),
                GeomFactory.createPlane(a, b, c));
        equalPair(tally, "two spheres of the same centre and radius", GeomFactory.createSphere(a, 2),
                GeomFactory.createSphere(a, 2));
        tally.that(!GeomFactory.createSphere(a, 2).equals(GeomFactory.createSphere(a, 3)),
                "spheres of radius 2 and 3 are equal");
        tally.that(!GeomFactory.createSphere(a, 2).equals(GeomFactory.createSphere(b, 2)),
                "spheres of different centres are equal");
        tally.that(!GeomFactory.createPlane(Vec3.Y, a).equals(GeomFactory.createPlane(Vec3.X, a)),
                "planes of different normals are equal");
        return tally.verdict();
    }

    static Verdict geomFactoryErrors() {
        final Tally tally = new Tally();
        final Point p = new Point(1, 2, 3), q = new Point(4, 0, 2), r = new Point(0, 4, -2);
        final Point nan = new Point(Float.NaN, 0, 0), inf = new Point(0, INF, 0);
        final Class<IllegalArgumentException> iae = IllegalArgumentException.class;
        tally.throwsOf(iae, "createPlane(null, b, c)", () -> GeomFactory.createPlane(null, q, r));
        tally.throwsOf(iae, "createPlane(a, null, c)", () -> GeomFactory.createPlane(p, null, r));
        tally.throwsOf(iae, "createPlane(a, b, null)", () -> GeomFactory.createPlane(p, q, null));
        tally.throwsOf(iae, "createPlane(NaN point, b, c)", () -> GeomFactory.createPlane(nan, q, r));
        tally.throwsOf(iae, "createPlane(a, infinite point, c)", () -> GeomFactory.createPlane(p, inf, r));
        tally.throwsOf(iae, "createPlane(collinear points)",
                () -> GeomFactory.createPlane(p, p.add(Vec3.X), p.add(Vec3.X.scale(2))));
        tally.throwsOf(iae, "createPlane((Vec3) null, supp)", () -> GeomFactory.createPlane((Vec3) null, p));
        tally.throwsOf(iae, "createPlane(n, null)", () -> GeomFactory.createPlane(Vec3.Y, null));
        tally.throwsOf(iae, "createPlane(zero normal, supp)", () -> GeomFactory.createPlane(Vec3.ZERO, p));
        tally.throwsOf(iae, "createPlane(NaN normal, supp)",
                () -> GeomFactory.createPlane(new Vec3(Float.NaN, 1, 0), p));
        tally.throwsOf(iae, "createPlane(n, NaN point)", () -> GeomFactory.createPlane(Vec3.Y, nan));
        tally.throwsOf(iae, "createSphere(null, 1)", () -> GeomFactory.createSphere(null, 1));
        tally.throwsOf(iae, "createSphere(NaN point, 1)", () -> GeomFactory.createSphere(nan, 1));
        tally.throwsOf(iae, "createSphere(m, 0)", () -> GeomFactory.createSphere(p, 0));
        tally.throwsOf(iae, "createSphere(m, -1)", () -> GeomFactory.createSphere(p, -1));
        tally.throwsOf(iae, "createSphere(m, NaN)", () -> GeomFactory.createSphere(p, Float.NaN));
        tally.throwsOf(iae, "createSphere(m, +inf)", () -> GeomFactory.createSphere(p, INF));
        tally.throwsOf(iae, "createTriangle(null, b, c)", () -> GeomFactory.createTriangle(null, q, r));
        tally.throwsOf(iae, "createTriangle(a, b, NaN point)", () -> GeomFactory.createTriangle(p, q, nan));
        return tally.verdict();
    }
}
