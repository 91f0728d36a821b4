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
import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;
import raytracer.primitive.FaceMaterials;
import raytracer.primitive.MeshPrimitive;
import raytracer.primitive.TwoSided;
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
 * edge in the plane x = 0 that the camera's centre column of samples runs along. {@link #far} moves
 * such a scene up to 10⁶ from the origin and looks at the extreme of one of its shapes through a
 * camera a few ulps wide.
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
        return scene(seed, null);
    }

    /**
     * The scene of that seed moved up to 10⁶ from the origin, each axis by its own amount (or none),
     * and seen through a narrow camera aimed at an extreme of one of its shapes: a sphere's extreme
     * along an axis, seen from across it (its silhouette), or a triangle's vertex, from any side.
     * The view is a few ulps of the extreme's coordinate wide, so its samples fall on both sides of the
     * roundings of the shapes' boxes.
     */
    static Scene far(final long seed) {
        final SplittableRandom r = new SplittableRandom(~seed);
        final float[] offset = new float[3];
        for (int axis = 0; axis < 3; axis++)
            offset[axis] = r.nextInt(4) == 0 ? 0 : (float) ((r.nextBoolean() ? 1 : -1) * Math.pow(10, r.nextDouble(0, 6)));
        return scene(seed, new Far(new Vec3(offset[0], offset[1], offset[2]), r));
    }

    /** How a far scene is moved, and the extremes of its shapes a narrow camera may be aimed at. */
    private static final class Far {
        final Vec3 offset;
        final SplittableRandom random;
        /** Per extreme: its point, and the axis along which it is extreme (−1: none, a triangle's vertex). */
        final List<Point> extremes = new ArrayList<>();
        final List<Integer> axes = new ArrayList<>();

        Far(final Vec3 offset, final SplittableRandom random) {
            this.offset = offset;
            this.random = random;
        }

        /** The six points c ± reach along the axes: a sphere's extremes, or the octahedron mesh's corners. */
        void aroundCentre(final Point c, final float reach) {
            for (int axis = 0; axis < 3; axis++)
                for (final int side : new int[] { -1, 1 }) {
                    final double[] p = { c.x(), c.y(), c.z() };
                    p[axis] += side * (double) reach;
                    extremes.add(new Point((float) p[0], (float) p[1], (float) p[2]));
                    axes.add(axis);
                }
        }

        void triangle(final Point... vertices) {
            for (final Point v : vertices) {
                extremes.add(v);
                axes.add(-1);
            }
        }

        /** A camera a few ulps wide, aimed at one of the extremes, from across its axis. */
        PerspectiveCamera camera() {
            // Two in three at an extreme along an axis where there is one: their boxes are rounded there.
            int i = random.nextInt(extremes.size());
            for (int again = 0; again < 2 && axes.get(i) < 0; again++)
                i = random.nextInt(extremes.size());
            final Point target = extremes.get(i);
            final int axis = axes.get(i);
            // From above the floor, and near enough that little stands between.
            final double[] view = { random.nextDouble(-1, 1), random.nextDouble(-1, 0), random.nextDouble(-1, 1) };
            final Vec3 up;
            if (axis >= 0) {
                // Across the axis of the extreme (the eye level with it), or a little tilted: the silhouette.
                view[axis] = random.nextBoolean() ? 0 : random.nextDouble(-1e-3, 1e-3);
                up = axis == 0 ? Vec3.X : axis == 1 ? Vec3.Y : Vec3.Z;
            } else {
                up = Math.abs(view[1]) < 0.9 * Math.sqrt(view[0] * view[0] + view[1] * view[1] + view[2] * view[2])
                        ? Vec3.Y : Vec3.X;
            }
            final double length = Math.sqrt(view[0] * view[0] + view[1] * view[1] + view[2] * view[2]);
            final double distance = random.nextDouble(1, 8);
            final Point eye = new Point((float) (target.x() - distance * view[0] / length),
                    (float) (target.y() - distance * view[1] / length), (float) (target.z() - distance * view[2] / length));
            // A few ulps of the extreme's coordinate (a vertex's largest) per row of samples.
            final float coordinate = axis >= 0 ? Math.abs(target.get(axis))
                    : Math.max(Math.abs(target.x()), Math.max(Math.abs(target.y()), Math.abs(target.z())));
            final float width = (float) (16 * Math.ulp(coordinate) * Math.pow(10, random.nextDouble(-1, 0.7)) / distance);
            return new PerspectiveCamera(eye, target, up, 1, width, 0.75f * width);
        }
    }

    private static Scene scene(final long seed, final Far far) {
        final SplittableRandom r = new SplittableRandom(seed);
        final Vec3 offset = far == null ? Vec3.ZERO : far.offset;
        final List<LightSource> lights = new ArrayList<>();
        final int lightCount = 1 + r.nextInt(3);
        final List<Point> sphereCentres = new ArrayList<>();
        final List<Obj> objects = new ArrayList<>();
        final List<Shader> shaders = shaders(r);
        objects.add(new StandardObj(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN.add(offset)), pick(shaders, r)));
        final int n = 3 + r.nextInt(20);
        for (int i = 0; i < n; i++) {
            final Shader shader = pick(shaders, r);
            switch (r.nextInt(8)) {
                case 0:
                case 1: {
                    final Point c = point(r, 4).add(offset);
                    final float radius = (float) r.nextDouble(0.3, 2);
                    sphereCentres.add(c);
                    if (far != null)
                        far.aroundCentre(c, radius);
                    objects.add(new StandardObj(GeomFactory.createSphere(c, radius), shader));
                    if (r.nextInt(3) == 0) // a coincident twin, shaded differently
                        objects.add(new StandardObj(GeomFactory.createSphere(c, radius), pick(shaders, r)));
                    break;
                }
                case 2:
                case 3: {
                    final Point a = point(r, 4).add(offset), b = point(r, 4).add(offset), c = point(r, 4).add(offset);
                    if (far != null)
                        far.triangle(a, b, c);
                    final FlatPrimitive t = (FlatPrimitive) GeomFactory.createTriangle(a, b, c);
                    objects.add(new StandardObj(r.nextBoolean() ? new TwoSided(t) : t, shader));
                    break;
                }
                case 4: // a triangle lying in the floor
                    objects.add(new StandardObj(GeomFactory.createTriangle(floor(r).add(offset), floor(r).add(offset),
                            floor(r).add(offset)), shader));
                    break;
                case 5: { // two triangles sharing an edge in the plane x = 0
                    final Point a = new Point(0, (float) r.nextDouble(0, 3), (float) r.nextDouble(-2, 2)).add(offset);
                    final Point b = new Point(0, (float) r.nextDouble(0, 3), (float) r.nextDouble(-2, 2)).add(offset);
                    if (far != null)
                        far.triangle(a, b);
                    objects.add(new StandardObj(GeomFactory.createTriangle(a, b, new Point(-2, 1, 0).add(offset)), shader));
                    objects.add(new StandardObj(GeomFactory.createTriangle(b, a, new Point(2, 1, 0).add(offset)),
                            pick(shaders, r)));
                    break;
                }
                case 6:
                    objects.add(new StandardObj(GeomFactory.createPlane(point(r, 1).sub(Point.ORIGIN).normalized(),
                            point(r, 6).add(offset)), shader));
                    break;
                default: {
                    final Point c = point(r, 3).add(offset);
                    final float size = (float) r.nextDouble(0.5, 2);
                    if (far != null)
                        far.aroundCentre(c, size);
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
            objects.add(new UserBall(point(r, 4).add(offset), (float) r.nextDouble(0.3, 1.5)));
        for (int i = 0; i < lightCount; i++) {
            // Sometimes inside a sphere: everything it would light is in that sphere's shadow.
            final Point at = !sphereCentres.isEmpty() && r.nextInt(4) == 0 ? pick(sphereCentres, r)
                    : new Point((float) r.nextDouble(-10, 10), (float) r.nextDouble(1, 12), (float) r.nextDouble(-12, 5))
                            .add(offset);
            lights.add(new PointLightSource(at, new Color((float) r.nextDouble(0.3, 1), (float) r.nextDouble(0.3, 1),
                    (float) r.nextDouble(0.3, 1))));
        }
        Collections.shuffle(objects, new Random(r.nextLong()));
        final PerspectiveCamera near = new PerspectiveCamera(
                new Point(0, (float) r.nextDouble(1, 6), (float) r.nextDouble(-12, -6)), Point.ORIGIN, Vec3.Y, 3, 4, 3);
        final PerspectiveCamera camera = far == null ? near : far.extremes.isEmpty() ? farAway(near, offset) : far.camera();
        return new StandardScene(camera, lights, nest(objects, r));
    }

    /** The near scene's camera, moved with the scene. */
    private static PerspectiveCamera farAway(final PerspectiveCamera near, final Vec3 offset) {
        return new PerspectiveCamera(near.position().add(offset), Point.ORIGIN.add(offset), Vec3.Y, 3, 4, 3);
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
