package raytracer.primitive;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Hit;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.GeomFactory;
import raytracer.geom.TriangleHit;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;
import raytracer.shade.SingleColor;

@Tag("project")
class MeshPrimitiveTest {

    @Test
    void hit_randomRays_sameAsTheCourseTriangles() {
        final TriangleMesh mesh = SubdividedOctahedron.generate(3, d -> 2 + d[0] * d[2]);
        final StandardObj meshObj = new StandardObj(new MeshPrimitive(mesh), new SingleColor(Color.GREEN));
        final SimpleAccelerator triangles = new SimpleAccelerator();
        for (int t = 0; t < mesh.triangleCount(); t++) {
            final Point[] p = new Point[3];
            for (int c = 0; c < 3; c++)
                p[c] = new Point(mesh.coordinate(mesh.corner(t, c), 0), mesh.coordinate(mesh.corner(t, c), 1),
                        mesh.coordinate(mesh.corner(t, c), 2));
            triangles.add(new StandardObj(GeomFactory.createTriangle(p[0], p[1], p[2]), new SingleColor(Color.GREEN)));
        }
        final SplittableRandom random = new SplittableRandom(8);
        int hits = 0;
        for (int i = 0; i < 3000; i++) {
            final Point o = new Point((float) random.nextDouble(-6, 6), (float) random.nextDouble(-6, 6), -8);
            final Ray ray = new Ray(o, new Point((float) random.nextDouble(-2, 2), (float) random.nextDouble(-2, 2), 0)
                    .sub(o).normalized());

            final Hit expected = triangles.hit(ray, null, 0, Float.POSITIVE_INFINITY);
            final Hit actual = meshObj.hit(ray, null, 0, Float.POSITIVE_INFINITY);

            assertEquals(expected.hits(), actual.hits(), "ray " + i);
            if (!expected.hits())
                continue;
            hits++;
            assertSame(meshObj, actual.get());
            assertEquals(expected.getParameter(), actual.getParameter(), "ray " + i);
            assertEquals(expected.getNormal(), actual.getNormal(), "ray " + i);
            assertEquals(expected.getPoint(), actual.getPoint(), "ray " + i);
        }
        assertTrue(hits > 1000, "only " + hits + " hits");
    }

    @Test
    void bbox_enclosesTheVertices() {
        final MeshPrimitive m = new MeshPrimitive(SubdividedOctahedron.generate(1, d -> 3));

        assertEquals(new Point(-3, -3, -3), m.bbox().getMin());
        assertEquals(new Point(3, 3, 3), m.bbox().getMax());
        assertTrue(m.bbox().hit(new Ray(new Point(0, 0, -10), Vec3.Z), 0, Float.POSITIVE_INFINITY).hits());
    }

    /** Two triangles in the plane z = 0: the first with texture coordinates, the second without. */
    private static final TriangleMesh HALF_TEXTURED = new TriangleMesh(new float[] { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 },
            new int[] { 0, 1, 2, 1, 3, 2 }, new float[0], new int[0], new float[] { 0.5f, 0.5f, 1.5f, 0.5f, 0.5f, 2 },
            new int[] { 0, 1, 2, -1, -1, -1 });

    private static Hit hitAt(final float x, final float y) {
        return new MeshPrimitive(HALF_TEXTURED).hit(new Ray(new Point(x, y, -1), Vec3.Z), null, 0, Float.POSITIVE_INFINITY);
    }

    @Test
    void hit_onATexturedTriangle_reportsItsInterpolatedTextureCoordinates() {
        final Hit h = hitAt(0.25f, 0.5f);

        assertEquals(0.75f, h.getUV().x(), 1e-6f);
        assertEquals(1.25f, h.getUV().y(), 1e-6f);
    }

    @Test
    void hit_onATriangleWithoutTextureCoordinates_reportsTheBarycentricOnes() {
        final Hit h = hitAt(0.75f, 0.75f);

        // (0.75, 0.75) = a + s·(b − a) + r·(c − a) for the corners a = (1, 0), b = (1, 1), c = (0, 1).
        assertEquals(0.5f, h.getUV().x(), 1e-6f);
        assertEquals(0.25f, h.getUV().y(), 1e-6f);
    }

    @Test
    void hit_reportsTheTrianglesNumberInTheMesh() {
        assertEquals(0, ((TriangleHit) hitAt(0.25f, 0.25f)).part());
        assertEquals(1, ((TriangleHit) hitAt(0.75f, 0.75f)).part());
    }
}
