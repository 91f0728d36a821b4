package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.math.MathContext;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tag;
import net.jqwik.api.statistics.Statistics;
import net.jqwik.api.statistics.StatisticsReport;

import raytracer.core.Hit;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * Spheres far from the ray origin and far from the world origin: the near distance stays accurate
 * and no ray through the sphere misses it, none beside it hits it. The reference solves the
 * quadratic exactly (in 34 decimal digits) for the same float inputs.
 */
@Tag("project")
class SphereStressTest {

    private static final MathContext MC = MathContext.DECIMAL128;

    /** A ray aimed at a given perpendicular distance (in radii) from a sphere's centre. */
    record Shot(Point centre, float radius, Ray ray) {
    }

    private static Arbitrary<Vec3> unit() {
        return Arbitraries.doubles().between(-1, 1).list().ofSize(3).filter(l -> {
            final double n = l.get(0) * l.get(0) + l.get(1) * l.get(1) + l.get(2) * l.get(2);
            return n > 0.01 && n <= 1;
        }).map(l -> new Vec3(l.get(0).floatValue(), l.get(1).floatValue(), l.get(2).floatValue()).normalized());
    }

    private static Arbitrary<Shot> shots(final double aim) {
        final Arbitrary<Double> radius = Arbitraries.doubles().between(-2, 2).map(e -> Math.pow(10, e));
        final Arbitrary<Double> distance = Arbitraries.doubles().between(0, 5).map(e -> Math.pow(10, e));
        final Arbitrary<Double> offset = Arbitraries.oneOf(Arbitraries.just(0.0),
                Arbitraries.doubles().between(0, 5).map(e -> Math.pow(10, e)));
        return Combinators.combine(radius, distance, offset, unit(), unit(), unit()).as((r, k, off, d, side, where) -> {
            final Point c = Point.ORIGIN.add(where.scale(off.floatValue()));
            final Vec3 perpendicular = d.cross(side).normalized();
            final float rf = r.floatValue();
            final Point target = c.add(perpendicular.scale((float) (aim * rf)));
            return new Shot(c, rf, new Ray(target.sub(d.scale((float) (k * rf))), d));
        }).filter(s -> s.ray.base().isFinite() && s.ray.dir().isFinite());
    }

    @Provide
    Arbitrary<Shot> throughHalfRadius() {
        return shots(0.5);
    }

    @Provide
    Arbitrary<Shot> besideAtOneAndAHalfRadii() {
        return shots(1.5);
    }

    private static BigDecimal big(final float f) {
        return new BigDecimal(f);
    }

    /** {squared perpendicular distance of the centre from the ray, near root}, exact for the float inputs. */
    private static BigDecimal[] reference(final Shot s) {
        final Point o = s.ray.base(), c = s.centre;
        final Vec3 d = s.ray.dir();
        final BigDecimal fx = big(o.x()).subtract(big(c.x())), fy = big(o.y()).subtract(big(c.y())),
                fz = big(o.z()).subtract(big(c.z()));
        final BigDecimal a = big(d.x()).pow(2).add(big(d.y()).pow(2)).add(big(d.z()).pow(2));
        final BigDecimal b = fx.multiply(big(d.x())).add(fy.multiply(big(d.y()))).add(fz.multiply(big(d.z())));
        final BigDecimal ff = fx.pow(2).add(fy.pow(2)).add(fz.pow(2));
        final BigDecimal perp2 = ff.subtract(b.pow(2).divide(a, MC));
        final BigDecimal disc = b.pow(2).subtract(a.multiply(ff.subtract(big(s.radius).pow(2))));
        final BigDecimal near = disc.signum() < 0 ? null : b.negate().subtract(disc.sqrt(MC)).divide(a, MC);
        return new BigDecimal[] { perp2, near };
    }

    private static Hit hit(final Shot s) {
        return GeomFactory.createSphere(s.centre, s.radius).hit(s.ray, null, 0, Float.POSITIVE_INFINITY);
    }

    @Property(tries = 20_000, seed = "20261213")
    @StatisticsReport(StatisticsReport.StatisticsReportMode.OFF)
    void hit_rayThroughTheSphere_isFoundWithAccurateDistance(@ForAll("throughHalfRadius") final Shot s) {
        final BigDecimal[] ref = reference(s);
        final double perp = Math.sqrt(ref[0].doubleValue()) / s.radius;
        Statistics.label("inputs still aim within 0.9 r").collect(perp <= 0.9);
        if (perp > 0.9)
            return;

        final Hit h = hit(s);

        assertTrue(h.hits(), "missed " + s);
        final double exact = ref[1].doubleValue();
        final double relative = Math.abs(h.getParameter() - exact) / exact;
        assertTrue(relative <= 1e-5, "relative distance error " + relative + " for " + s);
        Statistics.label("inputs still aim within 0.9 r").coverage(c -> c.check(true).percentage(p -> p > 95));
    }

    @Property(tries = 20_000, seed = "20261214")
    @StatisticsReport(StatisticsReport.StatisticsReportMode.OFF)
    void hit_rayBesideTheSphere_isNotFound(@ForAll("besideAtOneAndAHalfRadii") final Shot s) {
        final double perp = Math.sqrt(reference(s)[0].doubleValue()) / s.radius;
        Statistics.label("inputs still pass beyond 1.1 r").collect(perp >= 1.1);
        if (perp < 1.1)
            return;

        assertFalse(hit(s).hits(), "false hit " + s);
        Statistics.label("inputs still pass beyond 1.1 r").coverage(c -> c.check(true).percentage(p -> p > 95));
    }
}
