package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class Vec3Test {

    @Test
    void cross_xAndY_isZ() {
        assertEquals(Vec3.Z, Vec3.X.cross(Vec3.Y));
        assertEquals(Vec3.Z.neg(), Vec3.Y.cross(Vec3.X));
    }

    @Test
    void normalized_anyVector_hasUnitLength() {
        final Vec3 n = new Vec3(3, -4, 12).normalized();

        assertEquals(1, n.norm(), 1e-6);
        assertEquals(new Vec3(3 / 13f, -4 / 13f, 12 / 13f), n);
    }

    @Test
    void sdotNorm_ofThreeFourTwelve() {
        final Vec3 v = new Vec3(3, 4, 12);

        assertEquals(169, v.sdot());
        assertEquals(13, v.norm());
    }

    @Test
    void angle_perpendicularAndParallel_isCosine() {
        assertEquals(0, Vec3.X.angle(new Vec3(0, 5, 0)), 1e-7);
        assertEquals(1, new Vec3(2, 2, 0).angle(new Vec3(1, 1, 0)), 1e-6);
        assertEquals(Math.sqrt(0.5), new Vec3(1, 1, 0).angle(Vec3.X), 1e-6);
    }

    @Test
    void reflect_atNormal_mirrorsNormalComponent() {
        final Vec3 r = new Vec3(1, -1, 0).reflect(Vec3.Y);

        assertEquals(new Vec3(1, 1, 0), r);
    }
}
