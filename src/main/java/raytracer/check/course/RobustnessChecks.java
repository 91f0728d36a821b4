package raytracer.check.course;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.core.def.Accelerator;
import raytracer.core.def.BVHBase;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.shade.ShaderFactory;
import raytracer.shade.SingleColor;

/**
 * Where float arithmetic breaks textbook ray tests: spheres far away in radii (the quadratic's
 * cancellation), rays grazing planes far from the origin, rays through the shared vertices and
 * edges of a closed mesh (leaks between neighbouring triangles), and shadow rays that start on the
 * surface they leave (acne) or must be stopped by an occluder (leaks). Each counts its failures.
 */
final class RobustnessChecks {

    private static final float INF = Float.POSITIVE_INFINITY;
    /** How far the rays start from the sphere, in radii. */
    private static final double[] DISTANCES = { 1e1, 1e2, 1e3, 1e4, 1e5 };
    private static final int RAYS = 1000;
    private static final double MAX_RELATIVE_ERROR = 1e-4;

    private RobustnessChecks() {
    }

    /**
     * White, diffuse only, no ambient: a point is black exactly when it is shadowed. Made by the
     * check that needs it, never when the catalog is read, so that a broken factory fails checks,
     * not the check JVM.
     */
    private static Shader diffuse() {
        return ShaderFactory.createPhong(new SingleColor(Color.WHITE), Color.BLACK, 1, 0, 1);
    }

    static List<Check> all() {
        return List.of(check("sphere-misses", setup -> sphereMisses()),
                check("sphere-false-hits", setup -> sphereFalseHits()),
                check("sphere-distance", setup -> sphereDistance()),
                check("plane-grazing", setup -> planeGrazing()),
                check("mesh-leaks", setup -> meshLeaks(false)),
                check("mesh-leaks-bvh", setup -> meshLeaks(true)),
                check("sphere-self-shadow", setup -> sphereSelfShadow()),
                check("plane-self-shadow", setup -> planeSelfShadow()),
                new Check(Catalog.ROBUSTNESS, "shadow-leaks", Basis.course(CourseText.SHADOW), setup -> shadowLeaks()));
    }

    /** Every robustness check is beyond the course: its scenes have no such scales or angles. */
    private static Check check(final String name, final Check.Body body) {
        return new Check(Catalog.ROBUSTNESS, name, Basis.beyond("float arithmetic at scales and angles the course's "
                + "scenes never reach (10 to 10^5 radii away, 10^5 from the origin, grazing rays, shared edges, "
                + "shadow rays at radii 10^-2 to 10^2); textbook float code fails it"), body);
    }

    static String count(final long n) {
        return String.format(Locale.ROOT, "%,d", n);
    }

    /** 1e5, 6.3e-4: one decimal of mantissa at most. */
    static String sci(final double x) {
        if (x == 0)
            return "0";
        int e = (int) Math.floor(Math.log10(Math.abs(x)));
        double m = Math.round(x / Math.pow(10, e) * 10) / 10.0;
        if (Math.abs(m) >= 10) {
            m /= 10;
            e++;
        }
        return (m == Math.rint(m) ? Long.toString((long) m) : String.format(Locale.ROOT, "%.1f", m)) + "e" + e;
    }

    /** Failures per distance, the farthest first, the words said once: "9 of 900 rays missed at 1e5 radii, 2 of 900 at 1e4 radii". */
    private static String perDistance(final List<String[]> counts, final String what) {
        final StringBuilder b = new StringBuilder();
        for (final String[] c : counts)
            b.append(b.length() == 0 ? c[0] + (what.isEmpty() ? "" : " " + what) + " at " : ", " + c[0] + " at ")
                    .append(c[1]);
        return b.toString();
    }

    private static String distance(final double k) {
        return k < 1e3 ? String.format(Locale.ROOT, "%.0f", k) + " radii" : sci(k) + " radii";
    }

    /** A sphere and a ray aimed at a given distance (in radii) from its centre, with the exact answer. */
    private record Shot(Point centre, float radius, Ray ray, double perpendicular, double near) {

        Hit hit() {
            final Primitive sphere = GeomFactory.createSphere(centre, radius);
            return sphere.hit(ray, new StandardObj(sphere, diffuse()), 0, INF);
        }
    }

    private static Vec3 unit(final SplittableRandom random) {
        while (true) {
            final Vec3 v = new Vec3((float) random.nextDouble(-1, 1), (float) random.nextDouble(-1, 1),
                    (float) random.nextDouble(-1, 1));
            final float s = v.sdot();
            if (s > 0.01f && s <= 1)
                return v.normalized();
        }
    }

    /**
     * A ray from k radii away aimed at aim radii beside the centre: radii 0.01 … 1e5, the centre at
     * the origin or up to 1e5 from it. The distances are computed in double from the float inputs.
     */
    private static Shot shot(final SplittableRandom random, final double k, final double aim) {
        while (true) {
            final float r = (float) Math.pow(10, random.nextDouble(-2, 5));
            final double offset = random.nextBoolean() ? 0 : Math.pow(10, random.nextDouble(0, 5));
            final Point c = Point.ORIGIN.add(unit(random).scale((float) offset));
            final Vec3 d = unit(random), perpendicular = d.cross(unit(random)).normalized();
            final Point target = c.add(perpendicular.scale((float) (aim * r)));
            final Ray ray = new Ray(target.sub(d.scale((float) (k * r))), d);
            if (!ray.base().isFinite() || !perpendicular.isFinite())
                continue;
            final Point o = ray.base();
            final double fx = (double) o.x() - c.x(), fy = (double) o.y() - c.y(), fz = (double) o.z() - c.z();
            final double dx = d.x(), dy = d.y(), dz = d.z();
            final double dd = dx * dx + dy * dy + dz * dz, b = (fx * dx + fy * dy + fz * dz) / dd;
            final double px = fx - b * dx, py = fy - b * dy, pz = fz - b * dz;
            final double perp2 = px * px + py * py + pz * pz;
            final double near = perp2 > (double) r * r ? Double.NaN : -b - Math.sqrt(((double) r * r - perp2) / dd);
            return new Shot(c, r, ray, Math.sqrt(perp2) / r, near);
        }
    }

    /** Per distance: rays that should hit and miss, and the worst relative error of those that hit. */
    private static final class Band {
        final double k;
        int checked, missed;
        double worst;

        Band(final double k) {
            this.k = k;
        }
    }

    private static List<Band> shootThrough() {
        final List<Band> bands = new ArrayList<>();
        final SplittableRandom random = new SplittableRandom(20261213);
        for (final double k : DISTANCES) {
            final Band band = new Band(k);
            for (int i = 0; i < RAYS; i++) {
                final Shot s = shot(random, k, 0.5);
                // The float inputs still aim well inside: the sphere must be hit.
                if (s.perpendicular() > 0.9)
                    continue;
                band.checked++;
                final Hit h = s.hit();
                if (!h.hits())
                    band.missed++;
                else
                    band.worst = Math.max(band.worst, Math.abs(h.getParameter() - s.near()) / s.near());
            }
            bands.add(band);
        }
        return bands;
    }

    private static String range() {
        return "(" + distance(DISTANCES[0]).replace(" radii", "") + " … " + distance(DISTANCES[DISTANCES.length - 1])
                + " away)";
    }

    private static Verdict sphereMisses() {
        final List<String[]> bad = new ArrayList<>();
        int checked = 0, missed = 0;
        for (final Band b : shootThrough()) {
            checked += b.checked;
            missed += b.missed;
            if (b.missed > 0)
                bad.add(0, new String[] { count(b.missed) + " of " + count(b.checked), distance(b.k) });
        }
        return (bad.isEmpty() ? Verdict.counted(checked, true, "0 of " + count(checked) + " rays missed " + range())
                : Verdict.fail(perDistance(bad, "rays missed"))).with("failed", missed).with("rays", checked);
    }

    private static Verdict sphereDistance() {
        final List<String[]> bad = new ArrayList<>();
        double worst = 0;
        for (final Band b : shootThrough()) {
            worst = Math.max(worst, b.worst);
            if (b.worst > MAX_RELATIVE_ERROR)
                bad.add(0, new String[] { sci(b.worst), distance(b.k) });
        }
        return (bad.isEmpty() ? Verdict.pass("relative error at most " + sci(worst) + " " + range())
                : Verdict.fail("relative error " + perDistance(bad, "") + " (limit " + sci(MAX_RELATIVE_ERROR) + ")"))
                .with("worstRelativeError", worst);
    }

    private static Verdict sphereFalseHits() {
        final SplittableRandom random = new SplittableRandom(20261214);
        final List<String[]> bad = new ArrayList<>();
        int total = 0, hits = 0;
        for (final double k : DISTANCES) {
            int checked = 0, hit = 0;
            for (int i = 0; i < RAYS; i++) {
                final Shot s = shot(random, k, 1.5);
                if (s.perpendicular() < 1.1)
                    continue;
                checked++;
                if (s.hit().hits())
                    hit++;
            }
            total += checked;
            hits += hit;
            if (hit > 0)
                bad.add(0, new String[] { count(hit) + " of " + count(checked), distance(k) });
        }
        return (bad.isEmpty() ? Verdict.counted(total, true, "0 of " + count(total) + " rays beside the sphere hit it "
                + range()) : Verdict.fail(perDistance(bad, "rays beside the sphere hit it"))).with("failed", hits)
                .with("rays", total);
    }

    /** Grazing rays onto planes far from the origin: every one hits, at an accurate distance. */
    private static Verdict planeGrazing() {
        final double[][] cases = { { 0.001, 10, 1e4 }, { 0.001, 10, 0 }, { 0.01, 100, 1e4 }, { 0.001, 1000, 1e5 } };
        final SplittableRandom random = new SplittableRandom(9);
        int missed = 0, total = 0;
        double worst = 0;
        String where = "";
        for (final double[] c : cases) {
            final double angle = c[0];
            final float distance = (float) c[1], offset = (float) c[2];
            for (int i = 0; i < RAYS; i++) {
                final Vec3 n = new Vec3((float) random.nextDouble(-1, 1), (float) random.nextDouble(0.2, 1),
                        (float) random.nextDouble(-1, 1)).normalized();
                final Point supp = new Point(offset, offset, -offset).add(new Vec3((float) random.nextDouble(-50, 50),
                        (float) random.nextDouble(-50, 50), (float) random.nextDouble(-50, 50)));
                final Vec3 along = n.cross(new Vec3(0.3f, 0.1f, 1)).normalized();
                final Vec3 d = along.scale((float) Math.cos(angle)).sub(n.scale((float) Math.sin(angle))).normalized();
                final Point o = supp.sub(d.scale(distance));
                final Primitive plane = GeomFactory.createPlane(n, supp);
                final Hit h = plane.hit(new Ray(o, d), new StandardObj(plane, diffuse()), 0, INF);
                total++;
                if (!h.hits()) {
                    missed++;
                    continue;
                }
                final double num = n.x() * ((double) supp.x() - o.x()) + n.y() * ((double) supp.y() - o.y())
                        + n.z() * ((double) supp.z() - o.z());
                final double den = (double) n.x() * d.x() + (double) n.y() * d.y() + (double) n.z() * d.z();
                final double error = Math.abs(h.getParameter() - num / den) / (num / den);
                if (error > worst) {
                    worst = error;
                    where = " at " + angle + " rad, offset " + sci(offset);
                }
            }
        }
        final String figure = count(missed) + " of " + count(total) + " grazing rays missed, relative error at most "
                + sci(worst) + (worst > MAX_RELATIVE_ERROR ? where + " (limit " + sci(MAX_RELATIVE_ERROR) + ")" : "");
        return Verdict.counted(total, missed == 0 && worst <= MAX_RELATIVE_ERROR, figure).with("failed", missed)
                .with("rays", total).with("worstRelativeError", worst);
    }

    /** Rays from inside a closed mesh exactly at its vertices and edge midpoints: none may escape. */
    private static Verdict meshLeaks(final boolean bvh) {
        final float[] offsets = { 0, 1e2f, 1e4f };
        final ClosedMesh mesh = ClosedMesh.bumpyBall(bvh ? 4 : 3);
        final Shader white = new SingleColor(Color.WHITE);
        final SplittableRandom random = new SplittableRandom(5);
        final List<String> bad = new ArrayList<>();
        int total = 0, escapedAll = 0;
        for (final float offset : offsets) {
            final Vec3 shift = new Vec3(offset, offset, offset);
            final Accelerator accel = bvh ? BvhChecks.emptyBvh() : new SimpleAccelerator();
            final List<Point> targets = mesh.addTo(accel, white, shift);
            if (bvh)
                ((BVHBase) accel).buildBVH();
            int escaped = 0;
            for (final Point target : targets) {
                final Point inside = Point.ORIGIN.add(shift).add(new Vec3((float) random.nextDouble(-0.1, 0.1),
                        (float) random.nextDouble(-0.1, 0.1), (float) random.nextDouble(-0.1, 0.1)));
                if (!accel.hit(new Ray(inside, target.sub(inside).normalized()), null, 0, INF).hits())
                    escaped++;
            }
            total += targets.size();
            escapedAll += escaped;
            if (escaped > 0)
                bad.add(0, count(escaped) + " of " + count(targets.size()) + " rays escaped at offset " + sci(offset));
        }
        final String what = count(mesh.triangles()) + " triangles" + (bvh ? " in a BVH" : "");
        return (bad.isEmpty()
                ? Verdict.counted(total, true, "0 of " + count(total) + " rays escaped (" + what + ", offsets 0, 1e2, 1e4)")
                : Verdict.fail(String.join(", ", bad) + " (" + what + ")")).with("failed", escapedAll).with("rays", total);
    }

    /** The worst case so far: failures of checked samples and where. */
    private static final class Worst {
        int failed, checked, total;
        String where = "";

        /** Keeps the case with the largest share of failures. */
        void record(final int failed, final int checked, final String where) {
            total += checked;
            if (failed > 0 && (this.failed == 0 || (double) failed / checked > (double) this.failed / this.checked)) {
                this.failed = failed;
                this.checked = checked;
                this.where = where;
            }
        }
    }

    private static Verdict verdict(final Worst w, final String failedWhat, final String passWhat) {
        final Verdict v = w.failed == 0 ? Verdict.counted(w.total, true, "0 of " + count(w.total) + " " + passWhat)
                : Verdict.fail(count(w.failed) + " of " + count(w.checked) + " " + failedWhat + " " + w.where);
        return v.with("failed", w.failed).with("points", w.failed == 0 ? w.total : w.checked);
    }

    private static Verdict sphereSelfShadow() {
        final float[][] cases = { { 0.01f, 0 }, { 0.01f, 1e2f }, { 0.01f, 1e4f }, { 0.01f, 1e5f }, { 1, 0 }, { 1, 1e4f },
                { 1, 1e5f }, { 100, 0 }, { 100, 1e4f }, { 100, 1e5f }, { 1e4f, 0 }, { 1e4f, 1e5f } };
        final Worst worst = new Worst();
        for (final float[] c : cases) {
            final float r = c[0], offset = c[1];
            final Point centre = new Point(offset, -offset, offset / 2);
            final Point light = centre.add(new Vec3(7, 11, -5).scale(r));
            final Scene scene = Scenes.withLight(light, new StandardObj(GeomFactory.createSphere(centre, r), diffuse()));
            final SplittableRandom random = new SplittableRandom(1);
            int black = 0, checked = 0;
            for (int i = 0; i < RAYS; i++) {
                final Vec3 m = unit(random);
                final Ray ray = new Ray(centre.add(m.scale(3 * r)), m.neg());
                final Hit h = scene.hit(ray);
                if (!h.hits() || h.getNormal().dot(light.sub(h.getPoint()).normalized()) <= 0.3f)
                    continue;
                checked++;
                if (Trace.primary(scene, ray).shade().equals(Color.BLACK))
                    black++;
            }
            worst.record(black, checked, "at radius " + sci(r) + ", offset " + sci(offset));
        }
        return verdict(worst, "lit points shadowed by their own sphere", "lit points of spheres shadowed by themselves");
    }

    private static Verdict planeSelfShadow() {
        final double[][] cases = { { 0.001, 0 }, { 0.01, 0 }, { 0.001, 1e4 }, { 0.01, 1e4 }, { 0.1, 1e4 }, { 0.01, 1e5 } };
        final Worst worst = new Worst();
        for (final double[] c : cases) {
            final double elevation = c[0];
            final float offset = (float) c[1];
            final Point supp = new Point(offset, offset, offset);
            final Vec3 n = new Vec3(0.3f, 1, -0.2f).normalized(), along = n.cross(Vec3.X).normalized();
            final Point light = supp.add(along.scale((float) (1000 * Math.cos(elevation)))
                    .add(n.scale((float) (1000 * Math.sin(elevation)))));
            final Scene scene = Scenes.withLight(light, new StandardObj(GeomFactory.createPlane(n, supp), diffuse()));
            final SplittableRandom random = new SplittableRandom(3);
            int black = 0, checked = 0;
            for (int i = 0; i < RAYS; i++) {
                final Point p = supp.add(along.scale((float) random.nextDouble(-50, 50)))
                        .add(n.cross(along).scale((float) random.nextDouble(-50, 50)));
                final Point from = p.add(n.scale(10)).add(along.scale(3));
                final Ray ray = new Ray(from, p.sub(from).normalized());
                final Hit h = scene.hit(ray);
                if (!h.hits() || h.getNormal().dot(light.sub(h.getPoint()).normalized()) <= 0)
                    continue;
                checked++;
                if (Trace.primary(scene, ray).shade().equals(Color.BLACK))
                    black++;
            }
            worst.record(black, checked, "with the light " + elevation + " rad above the plane, offset " + sci(offset));
        }
        return verdict(worst, "lit points of a plane shadowed by itself", "lit points of planes shadowed by themselves");
    }

    private static Verdict shadowLeaks() {
        final float[][] cases = { { 0.01f, 0 }, { 0.01f, 1e4f }, { 1, 0 }, { 1, 1e4f }, { 1, 1e5f }, { 100, 0 },
                { 100, 1e4f }, { 1e4f, 0 }, { 1e4f, 1e5f } };
        final Worst worst = new Worst();
        for (final float[] c : cases) {
            final float r = c[0], offset = c[1];
            final Point centre = new Point(offset, offset, -offset);
            final Point light = centre.add(new Vec3(0, 10 * r, 0));
            // A sphere twice as wide halfway to the light covers the whole lit cap.
            final Obj occluder = new StandardObj(GeomFactory.createSphere(centre.add(new Vec3(0, 5 * r, 0)), 2 * r),
                    new SingleColor(Color.RED));
            final Scene scene = Scenes.withLight(light, new StandardObj(GeomFactory.createSphere(centre, r), diffuse()),
                    occluder);
            final SplittableRandom random = new SplittableRandom(2);
            int leaks = 0, checked = 0;
            for (int i = 0; i < RAYS; i++) {
                final Vec3 m = unit(random);
                final Vec3 side = new Vec3(m.x(), 0, m.z());
                if (m.y() < 0.3f || side.sdot() < 0.01f)
                    continue;
                // From the side, below the occluder, straight at the lit cap.
                final Point p = centre.add(m.scale(r));
                final Ray ray = new Ray(p.add(side.normalized().scale(2.5f * r)), side.normalized().neg());
                final Hit h = scene.hit(ray);
                if (!h.hits() || h.getNormal().dot(light.sub(h.getPoint()).normalized()) <= 0)
                    continue;
                checked++;
                if (!Trace.primary(scene, ray).shade().equals(Color.BLACK))
                    leaks++;
            }
            worst.record(leaks, checked, "at radius " + sci(r) + ", offset " + sci(offset));
        }
        return verdict(worst, "shadowed points lit through the occluder", "shadowed points lit through an occluder");
    }
}
