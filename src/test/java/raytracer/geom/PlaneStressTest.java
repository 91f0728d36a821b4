package raytracer.geom;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import raytracer.core.Hit;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/** Grazing rays far from the origin: the plane distance stays accurate against an exact reference. */
@Tag("project")
class PlaneStressTest {

    private static BigDecimal big(final float f) {
        return new BigDecimal(f);
    }

    @ParameterizedTest(name = "angle {0} rad, distance {1}, offset {2}")
    @CsvSource({ "0.001, 10, 1e4", "0.001, 10, 0", "0.01, 100, 1e4", "0.001, 1000, 1e5" })
    void hit_grazingRay_distanceWithinRelativeError(final double angle, final float distance, final float offset) {
        final SplittableRandom random = new SplittableRandom(9);
        double worst = 0;
        for (int i = 0; i < 5000; i++) {
            final Vec3 n = new Vec3((float) random.nextDouble(-1, 1), (float) random.nextDouble(0.2, 1),
                    (float) random.nextDouble(-1, 1)).normalized();
            final Point supp = new Point(offset, offset, -offset).add(new Vec3((float) random.nextDouble(-50, 50),
                    (float) random.nextDouble(-50, 50), (float) random.nextDouble(-50, 50)));
            final Vec3 along = n.cross(new Vec3(0.3f, 0.1f, 1)).normalized();
            // Down onto the plane at the given angle, from the given distance.
            final Vec3 d = along.scale((float) Math.cos(angle)).sub(n.scale((float) Math.sin(angle))).normalized();
            final Point o = supp.sub(d.scale(distance));

            final Hit h = GeomFactory.createPlane(n, supp).hit(new Ray(o, d), null, 0, Float.POSITIVE_INFINITY);

            assertTrue(h.hits(), "grazing ray " + i + " missed");
            final MathContext mc = MathContext.DECIMAL128;
            final BigDecimal num = big(n.x()).multiply(big(supp.x()).subtract(big(o.x())))
                    .add(big(n.y()).multiply(big(supp.y()).subtract(big(o.y()))))
                    .add(big(n.z()).multiply(big(supp.z()).subtract(big(o.z()))));
            final BigDecimal den = big(n.x()).multiply(big(d.x())).add(big(n.y()).multiply(big(d.y())))
                    .add(big(n.z()).multiply(big(d.z())));
            final double exact = num.divide(den, mc).doubleValue();
            worst = Math.max(worst, Math.abs(h.getParameter() - exact) / exact);
        }
        assertTrue(worst <= 1e-4, "worst relative distance error " + worst);
    }
}
