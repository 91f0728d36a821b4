package raytracer.compile;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;

import raytracer.Bits;
import raytracer.core.LightSource;
import raytracer.core.Obj;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Renderer;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.def.BVH;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;
import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;
import raytracer.primitive.MeshPrimitive;
import raytracer.shade.ShaderFactory;
import raytracer.shade.SingleColor;

/**
 * The compiled engine gives exactly the course path's pixels: the same 8-bit pixels and the same
 * float bits of every running mean, on seeded random scenes and on the ties that decide between
 * objects at equal distances.
 */
@Tag("project")
@net.jqwik.api.Tag("project")
class EngineEqualityTest {

    /** 16 × 12 pixels at supersample 2: the centre column of samples lies exactly in the plane x = 0. */
    private static final int W = 16, H = 12;

    private static float[] linear(final Scene scene, final Renderer.Engine engine, final int s, final boolean adaptive)
            throws Exception {
        final Renderer r = new Renderer(scene, W, H, s, engine);
        return (adaptive ? r.adaptive(2 / 255f) : r).renderLinear(0, 0, W, H).call();
    }

    private static int[] pixels(final Scene scene, final Renderer.Engine engine) throws Exception {
        return new Renderer(scene, W, H, 2, engine).render(0, 0, W, H).call().pixels;
    }

    @Property(tries = 1000, seed = "20261214")
    void renderLinear_randomScene_sameBitsInBothEngines(@ForAll final long seed) throws Exception {
        final Scene scene = RandomScenes.scene(seed);

        Bits.assertBitsEqual(linear(scene, Renderer.Engine.COURSE, 2, false),
                linear(scene, Renderer.Engine.COMPILED, 2, false), "scene " + seed);
    }

    @Property(tries = 200, seed = "20261215")
    void render_randomScene_samePixelsInBothEngines(@ForAll final long seed) throws Exception {
        final Scene scene = RandomScenes.scene(seed);

        assertArrayEquals(pixels(scene, Renderer.Engine.COURSE), pixels(scene, Renderer.Engine.COMPILED),
                "scene " + seed);
    }

    @Property(tries = 200, seed = "20261216")
    void renderLinear_randomSceneAdaptive_sameBitsInBothEngines(@ForAll final long seed) throws Exception {
        final Scene scene = RandomScenes.scene(seed);

        Bits.assertBitsEqual(linear(scene, Renderer.Engine.COURSE, 3, true),
                linear(scene, Renderer.Engine.COMPILED, 3, true), "scene " + seed);
    }

    @Property(tries = 300, seed = "20261217")
    void renderLinear_randomSceneFarAwayThroughANarrowCamera_sameBitsInBothEngines(@ForAll final long seed)
            throws Exception {
        final Scene scene = RandomScenes.far(seed);

        Bits.assertBitsEqual(linear(scene, Renderer.Engine.COURSE, 2, false),
                linear(scene, Renderer.Engine.COMPILED, 2, false), "far scene " + seed);
    }

    /** A shape alone, seen through a camera at (offset + eye) looking at (offset + at) with a view a few ulps wide. */
    private static Scene grazing(final Primitive shape, final Point eye, final Point at, final Vec3 up, final float width) {
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(new StandardObj(shape, new SingleColor(Color.RED)));
        return new StandardScene(new PerspectiveCamera(eye, at, up, 1, width, width),
                List.of(new PointLightSource(eye, Color.WHITE)), accel);
    }

    /** 96 × 96 samples, one each, in both engines: the same bits, and the shape in some of them, not all. */
    private static void assertSameSilhouette(final Scene scene, final String what) throws Exception {
        final Renderer course = new Renderer(scene, 96, 96, 1, Renderer.Engine.COURSE);
        final Renderer compiled = new Renderer(scene, 96, 96, 1, Renderer.Engine.COMPILED);
        final float[] a = course.renderLinear(0, 0, 96, 96).call(), b = compiled.renderLinear(0, 0, 96, 96).call();

        Bits.assertBitsEqual(a, b, what);
        int lit = 0;
        for (int i = 0; i < a.length; i += 3)
            lit += a[i] > 0 ? 1 : 0;
        assertTrue(lit > 96 && lit < 96 * 95, what + ": " + lit + " of 9216 samples on the shape");
    }

    /**
     * The review's case: a sphere far from the origin seen across its extreme along x through a view
     * a few ulps of x wide. The float c + r rounded to nearest lies inside the sphere there.
     */
    @ParameterizedTest
    @CsvSource({ "1e3, 0.3", "1e5, 0.3", "1e6, 0.7", "-1e6, 0.7", "3e4, 2e-3" })
    void renderLinear_sphereFarAwaySeenAcrossItsExtreme_sameBitsInBothEngines(final float x, final float r)
            throws Exception {
        final float extreme = (float) ((double) x + r), width = 8 * Math.ulp(extreme) / 20;
        for (final Vec3 across : List.of(Vec3.Y, Vec3.Z)) {
            final Point at = new Point(extreme, 0, 0);
            final Scene scene = grazing(GeomFactory.createSphere(new Point(x, 0, 0), r), at.sub(across.scale(20)), at,
                    Vec3.X, width);

            assertSameSilhouette(scene, "sphere at x " + x + " with r " + r + ", seen along " + across);
        }
    }

    /** A triangle's corner far from the origin, and a mesh's, seen grazingly through a view a few ulps wide. */
    @ParameterizedTest
    @ValueSource(floats = { 1e3f, 1e5f, -1e6f })
    void renderLinear_cornerFarAwaySeenGrazingly_sameBitsInBothEngines(final float x) throws Exception {
        final Point corner = new Point(x, 0, 0);
        final Primitive triangle = GeomFactory.createTriangle(corner, new Point(x - 1, 0.5f, 0), new Point(x - 1, -0.5f, 0));
        final TriangleMesh ball = SubdividedOctahedron.generate(2, d -> 1).transformed(1, x - 1, 0, 0);
        final float width = 8 * Math.ulp(x) / 20;
        final Point eye = new Point(x, 0.001f, -20);

        assertSameSilhouette(grazing(triangle, eye, corner, Vec3.Y, width), "triangle's corner at " + x);
        assertSameSilhouette(grazing(new MeshPrimitive(ball), eye, corner, Vec3.Y, width), "mesh's corner at " + x);
    }

    /** A scene looking straight down at the origin through a narrow image, the objects added in the given order. */
    private static Scene lookingDown(final Obj... objects) {
        final SimpleAccelerator accel = new SimpleAccelerator();
        for (final Obj o : objects)
            accel.add(o);
        return new StandardScene(new PerspectiveCamera(new Point(0, 5, 0), Point.ORIGIN, Vec3.Z, 1, 0.01f, 0.01f),
                List.of(new PointLightSource(new Point(0, 10, 0), Color.WHITE)), accel);
    }

    private static final Obj FLOOR = new StandardObj(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN),
            ShaderFactory.createCheckerBoard(new SingleColor(Color.BLACK), new SingleColor(Color.WHITE), 1));
    private static final Obj IN_FLOOR = new StandardObj(GeomFactory.createTriangle(new Point(-9, 0, -9),
            new Point(9, 0, -9), new Point(0, 0, 9)), new SingleColor(Color.RED));

    /** The colour of a one-sample image: a ray nearly straight at the origin. */
    private static int centre(final Scene scene, final Renderer.Engine engine) throws Exception {
        return new Renderer(scene, 1, 1, 1, engine).render(0, 0, 1, 1).call().pixels[0];
    }

    @Test
    void render_triangleInThePlaneAddedLast_thePlaneWins() throws Exception {
        final Scene scene = lookingDown(FLOOR, IN_FLOOR);

        assertEquals(0xffffff, centre(scene, Renderer.Engine.COURSE));
        assertEquals(0xffffff, centre(scene, Renderer.Engine.COMPILED));
    }

    @Test
    void render_triangleInThePlaneAddedFirst_theTriangleWins() throws Exception {
        final Scene scene = lookingDown(IN_FLOOR, FLOOR);

        assertEquals(0xff0000, centre(scene, Renderer.Engine.COURSE));
        assertEquals(0xff0000, centre(scene, Renderer.Engine.COMPILED));
    }

    @Test
    void render_coincidentSpheres_theEarlierWins() throws Exception {
        final Obj blue = new StandardObj(GeomFactory.createSphere(new Point(0, 1, 0), 1), new SingleColor(Color.BLUE));
        final Obj green = new StandardObj(GeomFactory.createSphere(new Point(0, 1, 0), 1), new SingleColor(Color.GREEN));

        assertEquals(0x00ff00, centre(lookingDown(green, blue), Renderer.Engine.COMPILED));
        assertEquals(0x0000ff, centre(lookingDown(blue, green), Renderer.Engine.COMPILED));
        assertEquals(0x0000ff, centre(lookingDown(blue, green), Renderer.Engine.COURSE));
    }

    /**
     * A mesh whose edges lie in the plane x = 0, which the centre column of samples runs along: rays
     * through an edge hit both of its triangles at the same distance, and the triangles' normals
     * differ. Held as one mesh, or as the course holds a model (a StandardObj per triangle in a
     * course BVH), in either engine, it shows the same picture.
     */
    @Test
    void renderLinear_meshWithRaysThroughItsEdges_sameBitsAsTheCourseBvhOfItsTriangles() throws Exception {
        final TriangleMesh mesh = SubdividedOctahedron.generate(3, d -> 1.5);
        final Shader shader = ShaderFactory.createPhong(new RandomScenes.NormalShader(), Color.BLACK, 0.8f, 0.6f, 8);
        final SimpleAccelerator asMesh = new SimpleAccelerator();
        asMesh.add(new StandardObj(new MeshPrimitive(mesh), shader));
        final BVH bvh = new BVH();
        for (int t = 0; t < mesh.triangleCount(); t++)
            bvh.add(new StandardObj(GeomFactory.createTriangle(vertex(mesh, t, 0), vertex(mesh, t, 1), vertex(mesh, t, 2)),
                    shader));
        bvh.buildBVH();
        final SimpleAccelerator asCourseBvh = new SimpleAccelerator();
        asCourseBvh.add(bvh);
        final PerspectiveCamera camera = new PerspectiveCamera(new Point(0, 0.7f, -6), Point.ORIGIN, Vec3.Y, 3, 4, 3);
        final List<LightSource> lights = List.of(new PointLightSource(new Point(-4, 6, -8), Color.WHITE));

        final float[] course = linear(new StandardScene(camera, lights, asCourseBvh), Renderer.Engine.COURSE, 2, false);

        Bits.assertBitsEqual(course, linear(new StandardScene(camera, lights, asCourseBvh), Renderer.Engine.COMPILED, 2,
                false), "course BVH, compiled");
        Bits.assertBitsEqual(course, linear(new StandardScene(camera, lights, asMesh), Renderer.Engine.COMPILED, 2, false),
                "one mesh, compiled");
        Bits.assertBitsEqual(course, linear(new StandardScene(camera, lights, asMesh), Renderer.Engine.COURSE, 2, false),
                "one mesh, course");
    }

    private static Point vertex(final TriangleMesh mesh, final int t, final int c) {
        final int v = mesh.corner(t, c);
        return new Point(mesh.coordinate(v, 0), mesh.coordinate(v, 1), mesh.coordinate(v, 2));
    }

    @Test
    void renderLinear_lightInsideASphere_sameBitsInBothEngines() throws Exception {
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(FLOOR);
        accel.add(new StandardObj(GeomFactory.createSphere(new Point(0, 1, 0), 1), ShaderFactory
                .createPhong(new SingleColor(Color.WHITE), new Color(0.1f, 0.1f, 0.1f), 0.8f, 0.5f, 10)));
        accel.add(new StandardObj(GeomFactory.createSphere(new Point(2, 1, 1), 0.7f), ShaderFactory
                .createPhong(new SingleColor(Color.YELLOW), new Color(0.1f, 0.1f, 0.1f), 0.8f, 0.5f, 10)));
        final Scene scene = new StandardScene(new PerspectiveCamera(new Point(0, 4, -8), Point.ORIGIN, Vec3.Y, 3, 4, 3),
                List.of(new PointLightSource(new Point(0, 1, 0), Color.WHITE),
                        new PointLightSource(new Point(-5, 8, -5), new Color(0.5f, 0.4f, 0.3f))),
                accel);

        Bits.assertBitsEqual(linear(scene, Renderer.Engine.COURSE, 2, false),
                linear(scene, Renderer.Engine.COMPILED, 2, false), "light inside a sphere");
    }
}
