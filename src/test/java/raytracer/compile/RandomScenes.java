package raytracer.compile;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Random;
import java.util.SplittableRandom;

import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Obj;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.core.def.Accelerator;
import raytracer.core.def.BVH;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.BBox;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.image.TextureImage;
import raytracer.mesh.FaceMaterials;
import raytracer.mesh.MeshPrimitive;
import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;
import raytracer.mesh.TwoSided;
import raytracer.shade.ShaderFactory;
import raytracer.shade.Texture;
import raytracer.shade.SingleColor;

/**
 * Seeded random course scenes for comparing the engines: spheres, triangles, planes and meshes in
 * lists and BVHs in random orders, in one scene of five also an object of a user's own class (so
 * that scene is not compiled, and the engine's fallback is compared), shaded by nested colours,
 * checkerboards, Phong materials, textures (on meshes with texture coordinates too), materials per
 * face of a mesh and by shaders of a user's own, under one to three lights.
 * Triangles and meshes are one- or two-sided, meshes flat or smooth. Ties are made on purpose: triangles lying in the floor, coincident spheres, triangles sharing an
 * edge in the plane x = 0 that the camera's centre column of samples runs along.
 */
final class RandomScenes {

    private RandomScenes() {
    }

    /** A shader of a user's own: colours by the normal, so it needs the hit's geometry. */
    static final class NormalShader implements Shader {
        @Override
        public Color shade(final Hit hit, final Trace trace) {
            final Vec3 n = hit.getNormal();
            return new Color(Math.abs(n.x()), Math.abs(n.y()), Math.abs(n.z()));
        }
    }

    /** A user's subclass that shades differently than the class it extends describes itself. */
    static final class Darker extends SingleColor {
        Darker(final Color c) {
            super(c);
        }

        @Override
        public Color shade(final Hit hit, final Trace trace) {
            return super.shade(hit, trace).scale(0.5f);
        }
    }

    /** An object of a user's own class: a sphere it searches itself, shaded red. */
    static final class UserBall implements Obj {
        private final Obj inner;

        UserBall(final Point c, final float r) {
            inner = new StandardObj(GeomFactory.createSphere(c, r), new SingleColor(Color.RED));
        }

        @Override
        public BBox bbox() {
            return inner.bbox();
        }

        @Override
        public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
            return inner.hit(ray, obj, tmin, tmax);
        }

        @Override
        public Color shade(final Hit hit, final Trace trace) {
            return Color.RED;
        }
    }

    static Scene scene(final long seed) {
        final SplittableRandom r = new SplittableRandom(seed);
        final List<LightSource> lights = new ArrayList<>();
        final int lightCount = 1 + r.nextInt(3);
        final List<Point> sphereCentres = new ArrayList<>();
        final List<Obj> objects = new ArrayList<>();
        final List<Shader> shaders = shaders(r);
        objects.add(new StandardObj(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN), pick(shaders, r)));
        final int n = 3 + r.nextInt(20);
        for (int i = 0; i < n; i++) {
            final Shader shader = pick(shaders, r);
            switch (r.nextInt(8)) {
                case 0:
                case 1: {
                    final Point c = point(r, 4);
                    final float radius = (float) r.nextDouble(0.3, 2);
                    sphereCentres.add(c);
                    objects.add(new StandardObj(GeomFactory.createSphere(c, radius), shader));
                    if (r.nextInt(3) == 0) // a coincident twin, shaded differently
                        objects.add(new StandardObj(GeomFactory.createSphere(c, radius), pick(shaders, r)));
                    break;
                }
                case 2:
                case 3: {
                    final FlatPrimitive t = (FlatPrimitive) GeomFactory.createTriangle(point(r, 4), point(r, 4), point(r, 4));
                    objects.add(new StandardObj(r.nextBoolean() ? new TwoSided(t) : t, shader));
                    break;
                }
                case 4: // a triangle lying in the floor
                    objects.add(new StandardObj(GeomFactory.createTriangle(floor(r), floor(r), floor(r)), shader));
                    break;
                case 5: { // two triangles sharing an edge in the plane x = 0
                    final Point a = new Point(0, (float) r.nextDouble(0, 3), (float) r.nextDouble(-2, 2));
                    final Point b = new Point(0, (float) r.nextDouble(0, 3), (float) r.nextDouble(-2, 2));
                    objects.add(new StandardObj(GeomFactory.createTriangle(a, b, new Point(-2, 1, 0)), shader));
                    objects.add(new StandardObj(GeomFactory.createTriangle(b, a, new Point(2, 1, 0)), pick(shaders, r)));
                    break;
                }
                case 6:
                    objects.add(new StandardObj(GeomFactory.createPlane(point(r, 1).sub(Point.ORIGIN).normalized(),
                            point(r, 6)), shader));
                    break;
                default: {
                    final Point c = point(r, 3);
                    final float size = (float) r.nextDouble(0.5, 2);
                    final TriangleMesh plain = SubdividedOctahedron.generate(r.nextInt(3), d -> 1)
                            .transformed(size, c.x(), c.y(), c.z());
                    final TriangleMesh ball = r.nextBoolean() ? textured(plain, r) : plain;
                    final MeshPrimitive mesh = new MeshPrimitive(r.nextBoolean() ? ball.smooth() : ball);
                    // Sometimes a material per face, as an MTL file's usemtl groups give.
                    final Shader faces = r.nextInt(3) == 0 ? faceMaterials(ball.triangleCount(), shaders, r) : shader;
                    objects.add(new StandardObj(r.nextBoolean() ? new TwoSided(mesh) : mesh, faces));
                }
            }
        }
        if (r.nextInt(5) == 0)
            objects.add(new UserBall(point(r, 4), (float) r.nextDouble(0.3, 1.5)));
        for (int i = 0; i < lightCount; i++) {
            // Sometimes inside a sphere: everything it would light is in that sphere's shadow.
            final Point at = !sphereCentres.isEmpty() && r.nextInt(4) == 0 ? pick(sphereCentres, r)
                    : new Point((float) r.nextDouble(-10, 10), (float) r.nextDouble(1, 12), (float) r.nextDouble(-12, 5));
            lights.add(new PointLightSource(at, new Color((float) r.nextDouble(0.3, 1), (float) r.nextDouble(0.3, 1),
                    (float) r.nextDouble(0.3, 1))));
        }
        Collections.shuffle(objects, new Random(r.nextLong()));
        final PerspectiveCamera camera = new PerspectiveCamera(
                new Point(0, (float) r.nextDouble(1, 6), (float) r.nextDouble(-12, -6)), Point.ORIGIN, Vec3.Y, 3, 4, 3);
        return new StandardScene(camera, lights, nest(objects, r));
    }

    /** The mesh with random texture coordinates at its vertices, some beyond [0, 1], where textures repeat. */
    private static TriangleMesh textured(final TriangleMesh mesh, final SplittableRandom r) {
        final float[] vertices = new float[3 * mesh.vertexCount()], textures = new float[2 * mesh.vertexCount()];
        for (int v = 0; v < mesh.vertexCount(); v++) {
            for (int k = 0; k < 3; k++)
                vertices[3 * v + k] = mesh.coordinate(v, k);
            textures[2 * v] = (float) r.nextDouble(-1.5, 2.5);
            textures[2 * v + 1] = (float) r.nextDouble(-1.5, 2.5);
        }
        final int[] triangles = new int[3 * mesh.triangleCount()];
        for (int t = 0; t < mesh.triangleCount(); t++)
            for (int c = 0; c < 3; c++)
                triangles[3 * t + c] = mesh.corner(t, c);
        return new TriangleMesh(vertices, triangles, new float[0], new int[0], textures, triangles);
    }

    /** A shader per triangle, picked from the scene's. */
    private static Shader faceMaterials(final int triangles, final List<Shader> shaders, final SplittableRandom r) {
        final int[] of = new int[triangles];
        for (int t = 0; t < triangles; t++)
            of[t] = r.nextInt(shaders.size());
        return new FaceMaterials(shaders, of);
    }

    /** A small image of random texels. */
    private static TextureImage image(final SplittableRandom r) {
        final int w = 1 + r.nextInt(4), h = 1 + r.nextInt(4);
        final int[] texels = new int[w * h];
        for (int i = 0; i < texels.length; i++)
            texels[i] = r.nextInt(1 << 24);
        return new TextureImage("random", w, h, texels);
    }

    /** The objects spread over a list, a BVH and a nested list, or all in one container. */
    private static Primitive nest(final List<Obj> objects, final SplittableRandom r) {
        final SimpleAccelerator top = new SimpleAccelerator();
        if (r.nextBoolean()) {
            objects.forEach(top::add);
            return top;
        }
        final BVH bvh = new BVH();
        final SimpleAccelerator inner = new SimpleAccelerator();
        for (final Obj o : objects)
            (r.nextInt(3) == 0 ? top : r.nextBoolean() ? bvh : inner).add(o);
        bvh.buildBVH();
        final Accelerator[] order = r.nextBoolean() ? new Accelerator[] { bvh, inner } : new Accelerator[] { inner, bvh };
        for (final Accelerator a : order)
            top.add(a);
        return top;
    }

    private static List<Shader> shaders(final SplittableRandom r) {
        final List<Shader> s = new ArrayList<>();
        for (int i = 0; i < 3; i++)
            s.add(new SingleColor(new Color((float) r.nextDouble(), (float) r.nextDouble(), (float) r.nextDouble())));
        s.add(ShaderFactory.createCheckerBoard(s.get(0), s.get(1), (float) r.nextDouble(0.2, 2)));
        s.add(ShaderFactory.createPhong(s.get(2), new Color(0.05f, 0.05f, 0.05f), (float) r.nextDouble(0, 1),
                (float) r.nextDouble(0, 1), (float) r.nextDouble(1, 60)));
        s.add(ShaderFactory.createPhong(s.get(3), new Color(0.1f, 0, 0.1f), 0.7f, r.nextBoolean() ? 0 : 0.8f, 20));
        s.add(ShaderFactory.createCheckerBoard(s.get(4), s.get(5), (float) r.nextDouble(0.2, 2)));
        s.add(ShaderFactory.createPhong(s.get(6), Color.BLACK, 0, 0, 5)); // no light terms: ambient only
        s.add(ShaderFactory.createPhong(s.get(4), new Color(0.02f, 0.03f, 0.01f), 0.5f, 0.4f, 12)); // Phong of a Phong
        s.add(new Texture(image(r), new Color((float) r.nextDouble(0.5, 1.2), 1, (float) r.nextDouble())));
        s.add(ShaderFactory.createPhong(s.get(s.size() - 1), new Color(0.05f, 0.05f, 0.05f), 0.9f, 0.3f, 8));
        if (r.nextInt(3) == 0)
            s.add(new NormalShader());
        if (r.nextInt(3) == 0)
            s.add(new Darker(Color.CYAN));
        return s;
    }

    private static Point point(final SplittableRandom r, final double range) {
        return new Point((float) r.nextDouble(-range, range), (float) r.nextDouble(0, range),
                (float) r.nextDouble(-range, range));
    }

    private static Point floor(final SplittableRandom r) {
        return new Point((float) r.nextDouble(-4, 4), 0, (float) r.nextDouble(-4, 4));
    }

    private static <T> T pick(final List<T> list, final SplittableRandom r) {
        return list.get(r.nextInt(list.size()));
    }
}
