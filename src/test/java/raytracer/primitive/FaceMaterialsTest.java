package raytracer.primitive;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import java.util.function.Function;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Hit;
import raytracer.core.Shader;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.mesh.TriangleMesh;
import raytracer.shade.SingleColor;

@Tag("project")
class FaceMaterialsTest {

    /** Two triangles side by side in the plane z = 0. */
    private static final TriangleMesh TWO = new TriangleMesh(new float[] { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 },
            new int[] { 0, 1, 2, 1, 3, 2 });
    private static final Shader FACES = new FaceMaterials(List.of(new SingleColor(Color.RED), new SingleColor(Color.BLUE)),
            new int[] { 1, 0 });

    /** The colour of the mesh, in the given form, where a ray from (x, y, z) straight to the plane hits it. */
    private static Color shadeAt(final Function<MeshPrimitive, Primitive> form, final float x, final float y,
            final float z) {
        final Ray ray = new Ray(new Point(x, y, z), new Vec3(0, 0, -Math.signum(z)));
        final Hit hit = form.apply(new MeshPrimitive(TWO)).hit(ray, null, 0, Float.POSITIVE_INFINITY);
        return FACES.shade(hit, null);
    }

    @Test
    void shade_eachTriangle_byItsOwnShader() {
        assertEquals(Color.BLUE, shadeAt(m -> m, 0.25f, 0.25f, -1));
        assertEquals(Color.RED, shadeAt(m -> m, 0.75f, 0.75f, -1));
    }

    @Test
    void shade_throughTwoSidedFromBehind_seesTheTriangle() {
        assertEquals(Color.RED, shadeAt(TwoSided::new, 0.75f, 0.75f, 1));
    }

    @Test
    void shade_hitOfAnotherPrimitive_throws() {
        final Hit hit = GeomFactory.createSphere(Point.ORIGIN, 1).hit(new Ray(new Point(0, 0, -5), Vec3.Z), null, 0,
                Float.POSITIVE_INFINITY);

        assertThrows(IllegalStateException.class, () -> FACES.shade(hit, null));
    }

    @Test
    void new_shaderIndexBeyondTheShaders_throws() {
        assertThrows(IllegalArgumentException.class, () -> new FaceMaterials(List.of(new SingleColor(Color.RED)),
                new int[] { 0, 1 }));
    }
}
