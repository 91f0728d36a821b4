package raytracer;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import org.junit.Test;
import org.junit.experimental.categories.Category;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.def.BVHBase;
import raytracer.core.def.BVH;
import raytracer.core.def.StandardObj;
import raytracer.geom.GeomFactory;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * A JUnit 4 test written the way the course's public tests are (org.junit.Test with a timeout, the
 * course API only), so that the build proves such tests run under mvn test through the vintage engine.
 */
@Category(ProjectTests.class)
public class CourseStyleJUnit4Test {

    @Test(timeout = 5000)
    public void sphere_hitStraightOn_hitsAtItsNearSide() {
        final Obj sphere = new StandardObj(GeomFactory.createSphere(new Point(0, 0, 5), 1), null);

        final Hit h = sphere.hit(new Ray(Point.ORIGIN, Vec3.Z), sphere, 0, Float.POSITIVE_INFINITY);

        assertTrue(h.hits());
        assertEquals(4, h.getParameter(), 1e-5);
    }

    @Test(timeout = 5000)
    public void bvh_ofOneObject_keepsItAndItsMinimumAsTheMaxOfMinimums() {
        final BVHBase bvh = new BVH();
        final Obj o = new StandardObj(GeomFactory.createSphere(new Point(1, 2, 3), 4), null);
        bvh.add(o);
        bvh.buildBVH();

        assertEquals(1, bvh.getObjects().size());
        assertTrue(o.bbox().getMin().equals(bvh.calculateMaxOfMinPoints()));
        assertTrue(o.bbox().getMin().equals(bvh.calculateMinMax().a));
    }
}
