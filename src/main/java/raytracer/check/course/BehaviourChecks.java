package raytracer.check.course;

import java.io.ByteArrayInputStream;
import java.io.FileNotFoundException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import raytracer.core.Hit;
import raytracer.core.OBJReader;
import raytracer.core.Obj;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.core.def.Accelerator;
import raytracer.core.def.BVH;
import raytracer.core.def.BVHBase;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.BBox;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.geom.Util;
import raytracer.math.Color;
import raytracer.math.Pair;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;
import raytracer.shade.ShaderFactory;
import raytracer.shade.SingleColor;

/**
 * The course's documented semantics, case by case: where a hit counts, which normal and texture
 * coordinates it reports, equality, the factories' exceptions, the OBJ reader, the BVH's contract
 * and the shaders' formulas.
 */
final class BehaviourChecks {

    private static final float INF = Float.POSITIVE_INFINITY;

    private BehaviourChecks() {
    }

    /** A plain shader, made by each check (not when the catalog is read: it may be the implementation's). */
    private static Shader gray() {
        return new SingleColor(Color.GRAY);
    }

    static List<Check> all() {
        return List.of(course("plane-hits", CourseText.PLANE, setup -> planeHits()),
                beyond("plane-normal-side", "which way a plane's normal points: not turned towards the ray, and "
                        + "(b − a) × (c − a) for three points; the course leaves both open (\"an arbitrary point p_e "
                        + "is chosen\")", setup -> planeNormalSide()),
                course("plane-uv", CourseText.PLANE_UV, setup -> planeUv()),
                beyond("hit-ranges", "hits outside [tmin, tmax] left out by Plane and Sphere: the course's text calls "
                        + "the range where a hit is \"good\", but its own Triangle compares a barycentric weight with it "
                        + "and its SimpleAccelerator keeps only hits nearer than tmax itself, so no picture depends on it",
                        setup -> ranges()),
                course("sphere-hits", CourseText.SPHERE, setup -> sphereHits()),
                course("sphere-normal-uv", CourseText.SPHERE_NORMAL_UV, setup -> sphereNormalUv()),
                beyond("triangle-hits", "the framework's Triangle, which the course hands out written: a test of the "
                        + "framework on the class path, not of a solution", setup -> triangleHits()),
                course("equals-hashcode", CourseText.EQUALS, setup -> equalsHashCode()),
                beyond("geom-factory-errors", "arguments that describe no shape (null, not finite, collinear points, a "
                        + "zero normal, a radius ≤ 0): the course's GeomFactory Javadoc states no exception",
                        setup -> geomFactoryErrors()),
                course("shader-factory-errors", CourseText.SHADER_FACTORY, setup -> shaderFactoryErrors()),
                course("obj-reader", CourseText.OBJ_READER, BehaviourChecks::objReader),
                beyond("obj-reader-file-name", "read(String) given a null or empty name: the Javadoc asks for "
                        + "IllegalArgumentException, but the course's skeleton hands that overload out written, as "
                        + "read(new FileInputStream(filename), ...), so it is not the solution's code; and, for a "
                        + "solution of the 2015–2021 BVHBase, read(InputStream) given null, which the 2015 Javadoc "
                        + "does not name (its clause speaks of the file name)",
                        setup -> objReaderFileName()),
                course("bvh-parts", CourseText.BVH_PARTS, setup -> bvhParts()),
                course("bvh-build", CourseText.BVH_BUILD, setup -> bvhBuild()),
                beyond("bvh-structure", "the tree seen through getObjects(): after buildBVH a node of more than "
                        + "THRESHOLD objects holds its two child BVHs, and each object is in one leaf. The text asks "
                        + "for nodes of two BVHs, but documents getObjects() only as \"the inner objects\", and a "
                        + "solution may keep its children in fields of its own", setup -> bvhStructure()),
                course("bvh-termination", CourseText.BVH_TERMINATION, setup -> bvhTermination()),
                beyond("bvh-empty", "a BVH without objects, built and searched: no scene of the course makes one",
                        setup -> bvhEmpty()),
                course("single-color-checkerboard", CourseText.SHADERS, setup -> singleColorAndCheckerBoard()),
                course("phong", CourseText.PHONG, setup -> phong()));
    }

    private static Check course(final String name, final String citation, final Check.Body body) {
        return new Check(Catalog.BEHAVIOUR, name, Basis.course(citation), body);
    }

    private static Check beyond(final String name, final String reason, final Check.Body body) {
        return new Check(Catalog.BEHAVIOUR, name, Basis.beyond(reason), body);
    }

    private static Hit hit(final Primitive p, final Ray ray, final float tmin, final float tmax) {
        return p.hit(ray, new StandardObj(p, gray()), tmin, tmax);
    }

    /** A hit for a ray whose hit lies at distance t, at that distance. */
    private static void hitAt(final Tally tally, final String what, final Primitive p, final Ray ray, final float t) {
        final Hit h = hit(p, ray, 0, INF);
        tally.that(h.hits(), what + ": no hit at t = " + t);
        if (h.hits())
            tally.near(t, h.getParameter(), 1e-4 * t, what + ": distance");
    }

    /** Hits and misses at the edges of [tmin, tmax] for a ray whose hit lies at distance t. */
    private static void intervalEdges(final Tally tally, final String what, final Primitive p, final Ray ray,
            final float t) {
        tally.that(!hit(p, ray, 0, t * 0.999f).hits(), what + ": hit although tmax = " + t * 0.999f + " < " + t);
        tally.that(!hit(p, ray, t * 1.001f, INF).hits(), what + ": hit although tmin = " + t * 1.001f + " > " + t);
        tally.that(hit(p, ray, t * 0.999f, t * 1.001f).hits(), what + ": no hit in [0.999 t, 1.001 t]");
    }

    /** The range [tmin, tmax] honoured by planes and spheres, and the sphere's far root not taken past tmin. */
    private static Verdict ranges() {
        final Tally tally = new Tally();
        intervalEdges(tally, "plane from above", GeomFactory.createPlane(Vec3.Y, Point.ORIGIN),
                new Ray(new Point(0.3f, 5, 0.2f), Vec3.Y.neg()), 5);
        final Primitive sphere = GeomFactory.createSphere(new Point(0, 0, 10), 2);
        intervalEdges(tally, "sphere", sphere, new Ray(Point.ORIGIN, Vec3.Z), 8);
        tally.that(!hit(sphere, new Ray(Point.ORIGIN, Vec3.Z), 9, INF).hits(),
                "tmin past the near root: the far root must not count (the nearer root only)");
        return tally.verdict();
    }

    private static Verdict planeHits() {
        final Tally tally = new Tally();
        final Primitive plane = GeomFactory.createPlane(Vec3.Y, Point.ORIGIN);
        final Ray down = new Ray(new Point(0.3f, 5, 0.2f), Vec3.Y.neg());
        hitAt(tally, "plane from above", plane, down, 5);
        final Obj obj = new StandardObj(plane, gray());
        final Hit h = plane.hit(down, obj, 0, INF);
        tally.that(h.hits() && h.get() == obj, "the hit does not report the object it was given");
        // On the plane, or lifted along the normal by 10^-4 as the course's Plane skeleton hands it out.
        tally.that(h.hits() && (h.getPoint().equals(new Point(0.3f, 0, 0.2f))
                || h.getPoint().equals(new Point(0.3f, 0.0001f, 0.2f))), "hit point " + (h.hits() ? h.getPoint() : null));
        tally.that(h.hits() && h.getNormal().equals(Vec3.Y), "normal from above " + (h.hits() ? h.getNormal() : null));
        tally.that(!hit(plane, new Ray(new Point(0, 1, 0), Vec3.X), 0, INF).hits(), "a parallel ray hits");
        tally.that(!hit(plane, new Ray(new Point(0, 5, 0), Vec3.Y), 0, INF).hits(), "a plane behind the ray is hit");
        final Primitive three = GeomFactory.createPlane(Point.ORIGIN, new Point(0, 0, 1), new Point(1, 0, 0));
        final Hit h3 = hit(three, down, 0, INF);
        tally.that(h3.hits() && Math.abs(h3.getNormal().dot(Vec3.Y)) > 1 - 1e-5,
                "three-point plane: the normal must be perpendicular to the plane, got " + (h3.hits() ? h3.getNormal() : null));
        return tally.verdict();
    }

    private static Verdict planeNormalSide() {
        final Tally tally = new Tally();
        final Primitive plane = GeomFactory.createPlane(Vec3.Y, Point.ORIGIN);
        final Hit below = hit(plane, new Ray(new Point(0, -5, 0), Vec3.Y), 0, INF);
        tally.that(below.hits() && below.getNormal().equals(Vec3.Y),
                "from below: the normal stays the plane's own (0, 1, 0), not turned towards the ray");
        // (b − a) × (c − a) for a = origin, b = +z, c = +x is +y.
        final Primitive three = GeomFactory.createPlane(Point.ORIGIN, new Point(0, 0, 1), new Point(1, 0, 0));
        final Hit h3 = hit(three, new Ray(new Point(0.3f, 5, 0.2f), Vec3.Y.neg()), 0, INF);
        tally.that(h3.hits() && h3.getNormal().equals(Vec3.Y), "three-point plane: the normal is (b − a) × (c − a)");
        return tally.verdict();
    }

    private static Verdict planeUv() {
        final Tally tally = new Tally();
        final Vec3 n = new Vec3(0.3f, 1, -0.2f).normalized();
        final Point supp = new Point(1, 2, 3);
        final Primitive plane = GeomFactory.createPlane(n, supp);
        final SplittableRandom random = new SplittableRandom(11);
        for (int i = 0; i < 10; i++) {
            final Point o = supp.add(n.scale(5)).add(new Vec3((float) random.nextDouble(-3, 3), 0,
                    (float) random.nextDouble(-3, 3)));
            final Hit h = hit(plane, new Ray(o, n.neg()), 0, INF);
            tally.that(h.hits(), "no hit straight down onto the plane");
            if (h.hits()) {
                final Vec2 expected = Util.computePlaneUV(n, supp, h.getPoint());
                tally.that(expected.equals(h.getUV()), "UV " + h.getUV() + ", computePlaneUV gives " + expected);
            }
        }
        return tally.verdict();
    }

    private static Verdict sphereHits() {
        final Tally tally = new Tally();
        final Primitive sphere = GeomFactory.createSphere(new Point(0, 0, 10), 2);
        hitAt(tally, "sphere", sphere, new Ray(Point.ORIGIN, Vec3.Z), 8);
        tally.that(!hit(sphere, new Ray(new Point(0, 0, 10), Vec3.Z), 0, INF).hits(), "a ray starting inside hits");
        tally.that(!hit(sphere, new Ray(Point.ORIGIN, Vec3.Z.neg()), 0, INF).hits(), "a sphere behind the ray is hit");
        tally.that(!hit(sphere, new Ray(new Point(2.01f, 0, 0), Vec3.Z), 0, INF).hits(), "a ray passing beside hits");
        tally.that(sphere.bbox().equals(BBox.create(new Point(-2, -2, 8), new Point(2, 2, 12))),
                "box " + sphere.bbox() + ", expected centre ± radius");
        return tally.verdict();
    }

    private static Verdict sphereNormalUv() {
        final Tally tally = new Tally();
        final Point c = new Point(1, -2, 10);
        final Primitive sphere = GeomFactory.createSphere(c, 3);
        final SplittableRandom random = new SplittableRandom(12);
        for (int i = 0; i < 10; i++) {
            final Ray ray = new Ray(new Point((float) random.nextDouble(-1, 3), (float) random.nextDouble(-4, 0), 0),
                    Vec3.Z);
            final Hit h = hit(sphere, ray, 0, INF);
            tally.that(h.hits(), "no hit for " + ray.base() + " towards +z");
            if (!h.hits())
                continue;
            final Vec3 fromCentre = h.getPoint().sub(c), radial = fromCentre.normalized();
            tally.that(h.getNormal().equals(radial), "normal " + h.getNormal() + ", outward unit " + radial);
            tally.near(1, h.getNormal().norm(), 1e-5, "the normal's length");
            // The vector from the centre, as the course text says, or that vector normalised.
            final Vec2 raw = Util.computeSphereUV(fromCentre), unit = Util.computeSphereUV(radial);
            tally.that(raw.equals(h.getUV()) || unit.equals(h.getUV()), "UV " + h.getUV() + ", computeSphereUV gives "
                    + unit + " (of the unit vector from the centre) or " + raw + " (of the vector itself)");
        }
        return tally.verdict();
    }

    private static Verdict triangleHits() {
        final Tally tally = new Tally();
        final Point a = new Point(0, 0, 2), b = new Point(4, 0, 2), c = new Point(0, 4, 2);
        final Primitive tri = GeomFactory.createTriangle(a, b, c);
        hitAt(tally, "triangle", tri, new Ray(new Point(1, 1, 0), Vec3.Z), 2);
        final Hit h = hit(tri, new Ray(new Point(1, 2, 0), Vec3.Z), 0, INF);
        tally.that(h.hits() && h.getNormal().equals(new Vec3(0, 0, -1)),
                "normal must be (c − a) × (b − a) normalised, (0, 0, -1)");
        tally.that(h.hits() && h.getUV().equals(new Vec2(0.25f, 0.5f)),
                "UV " + (h.hits() ? h.getUV() : null) + ", expected the barycentric (0.25, 0.5)");
        final Hit back = hit(tri, new Ray(new Point(1, 1, 5), Vec3.Z.neg()), 0, INF);
        tally.that(back.hits() && back.getNormal().equals(new Vec3(0, 0, -1)), "from behind: no hit or another normal");
        tally.that(!hit(tri, new Ray(new Point(3, 3, 0), Vec3.Z), 0, INF).hits(), "a ray beside the triangle hits");
        tally.that(!hit(tri, new Ray(new Point(1, 1, 0), Vec3.X), 0, INF).hits(), "a parallel ray hits");
        tally.that(hit(tri, new Ray(new Point(0, 0, 0), Vec3.Z), 0, INF).hits(), "a ray through a vertex misses");
        tally.that(hit(tri, new Ray(new Point(2, 2, 0), Vec3.Z), 0, INF).hits(), "a ray through an edge misses");
        return tally.verdict();
    }

    private static void equalPair(final Tally tally, final String what, final Object x, final Object y) {
        tally.that(x.equals(y), what + ": not equal");
        tally.that(x.hashCode() == y.hashCode(), what + ": equal but different hash codes");
    }

    private static Verdict equalsHashCode() {
        final Tally tally = new Tally();
        final Point a = new Point(1, 2, 3), b = new Point(4, 0, 2), c = new Point(0, 4, -2);
        equalPair(tally, "two planes from the same normal and point",
                GeomFactory.createPlane(new Vec3(0, 2, 0), a), GeomFactory.createPlane(new Vec3(0, 2, 0), a));
        equalPair(tally, "two planes from the same three points", GeomFactory.createPlane(a, b, c),
                GeomFactory.createPlane(a, b, c));
        equalPair(tally, "two spheres of the same centre and radius", GeomFactory.createSphere(a, 2),
                GeomFactory.createSphere(a, 2));
        tally.that(!GeomFactory.createSphere(a, 2).equals(GeomFactory.createSphere(a, 3)),
                "spheres of radius 2 and 3 are equal");
        tally.that(!GeomFactory.createSphere(a, 2).equals(GeomFactory.createSphere(b, 2)),
                "spheres of different centres are equal");
        tally.that(!GeomFactory.createPlane(Vec3.Y, a).equals(GeomFactory.createPlane(Vec3.X, a)),
                "planes of different normals are equal");
        return tally.verdict();
    }

    private static Verdict geomFactoryErrors() {
        final Tally tally = new Tally();
        final Point p = new Point(1, 2, 3), q = new Point(4, 0, 2), r = new Point(0, 4, -2);
        final Point nan = new Point(Float.NaN, 0, 0), inf = new Point(0, INF, 0);
        final Class<IllegalArgumentException> iae = IllegalArgumentException.class;
        tally.throwsOf(iae, "createPlane(null, b, c)", () -> GeomFactory.createPlane(null, q, r));
        tally.throwsOf(iae, "createPlane(a, null, c)", () -> GeomFactory.createPlane(p, null, r));
        tally.throwsOf(iae, "createPlane(a, b, null)", () -> GeomFactory.createPlane(p, q, null));
        tally.throwsOf(iae, "createPlane(NaN point, b, c)", () -> GeomFactory.createPlane(nan, q, r));
        tally.throwsOf(iae, "createPlane(a, infinite point, c)", () -> GeomFactory.createPlane(p, inf, r));
        tally.throwsOf(iae, "createPlane(collinear points)",
                () -> GeomFactory.createPlane(p, p.add(Vec3.X), p.add(Vec3.X.scale(2))));
        tally.throwsOf(iae, "createPlane((Vec3) null, supp)", () -> GeomFactory.createPlane((Vec3) null, p));
        tally.throwsOf(iae, "createPlane(n, null)", () -> GeomFactory.createPlane(Vec3.Y, null));
        tally.throwsOf(iae, "createPlane(zero normal, supp)", () -> GeomFactory.createPlane(Vec3.ZERO, p));
        tally.throwsOf(iae, "createPlane(NaN normal, supp)",
                () -> GeomFactory.createPlane(new Vec3(Float.NaN, 1, 0), p));
        tally.throwsOf(iae, "createPlane(n, NaN point)", () -> GeomFactory.createPlane(Vec3.Y, nan));
        tally.throwsOf(iae, "createSphere(null, 1)", () -> GeomFactory.createSphere(null, 1));
        tally.throwsOf(iae, "createSphere(NaN point, 1)", () -> GeomFactory.createSphere(nan, 1));
        tally.throwsOf(iae, "createSphere(m, 0)", () -> GeomFactory.createSphere(p, 0));
        tally.throwsOf(iae, "createSphere(m, -1)", () -> GeomFactory.createSphere(p, -1));
        tally.throwsOf(iae, "createSphere(m, NaN)", () -> GeomFactory.createSphere(p, Float.NaN));
        tally.throwsOf(iae, "createSphere(m, +inf)", () -> GeomFactory.createSphere(p, INF));
        tally.throwsOf(iae, "createTriangle(null, b, c)", () -> GeomFactory.createTriangle(null, q, r));
        tally.throwsOf(iae, "createTriangle(a, b, NaN point)", () -> GeomFactory.createTriangle(p, q, nan));
        return tally.verdict();
    }

    private static Verdict shaderFactoryErrors() {
        final Tally tally = new Tally();
        final Shader s = gray();
        final Color amb = Color.WHITE.scale(0.05f);
        final float nan = Float.NaN;
        final Class<IllegalArgumentException> iae = IllegalArgumentException.class;
        tally.throwsOf(iae, "createCheckerBoard(null, b, 1)", () -> ShaderFactory.createCheckerBoard(null, s, 1));
        tally.throwsOf(iae, "createCheckerBoard(a, null, 1)", () -> ShaderFactory.createCheckerBoard(s, null, 1));
        tally.throwsOf(iae, "createCheckerBoard(a, b, -1)", () -> ShaderFactory.createCheckerBoard(s, s, -1));
        tally.throwsOf(iae, "createCheckerBoard(a, b, NaN)", () -> ShaderFactory.createCheckerBoard(s, s, nan));
        tally.throwsOf(iae, "createCheckerBoard(a, b, +inf)", () -> ShaderFactory.createCheckerBoard(s, s, INF));
        final Edition edition = Edition.ofBvh();
        // 2015–2021's "must be positive" would reject 0 first; 2023–2024 says "non-negative" and so leaves it
        // to the zero rule, which both editions state. The older wording is read as the newer one settled it,
        // and either exception passes there.
        if (edition == Edition.EDITION_2015)
            tally.throwsOneOf(List.of(UnsupportedOperationException.class, iae), "createCheckerBoard(a, b, 0) (2015–2021)",
                    () -> ShaderFactory.createCheckerBoard(s, s, 0));
        else
            tally.throwsOf(UnsupportedOperationException.class, "createCheckerBoard(a, b, 0) (" + edition.years() + ")",
                    () -> ShaderFactory.createCheckerBoard(s, s, 0));
        tally.throwsOf(UnsupportedOperationException.class, "createCheckerBoard(a, b, 1e-6), zero within EPS",
                () -> ShaderFactory.createCheckerBoard(s, s, 1e-6f));
        tally.throwsOf(iae, "createPhong(null inner, ...)", () -> ShaderFactory.createPhong(null, amb, 1, 1, 1));
        tally.throwsOf(iae, "createPhong(inner, null ambient, ...)", () -> ShaderFactory.createPhong(s, null, 1, 1, 1));
        tally.throwsOf(iae, "createPhong(diffuse -1)", () -> ShaderFactory.createPhong(s, amb, -1, 1, 1));
        tally.throwsOf(iae, "createPhong(specular -1)", () -> ShaderFactory.createPhong(s, amb, 1, -1, 1));
        tally.throwsOf(iae, "createPhong(shininess -1)", () -> ShaderFactory.createPhong(s, amb, 1, 1, -1));
        tally.throwsOf(iae, "createPhong(diffuse NaN)", () -> ShaderFactory.createPhong(s, amb, nan, 1, 1));
        tally.throwsOf(iae, "createPhong(specular +inf)", () -> ShaderFactory.createPhong(s, amb, 1, INF, 1));
        tally.throwsOf(iae, "createPhong(shininess NaN)", () -> ShaderFactory.createPhong(s, amb, 1, 1, nan));
        // Zero coefficients: "must be positive" (2015–2021) against "non-negative" (2023–2024); only the
        // newer wording is definite.
        if (edition != Edition.EDITION_2015)
            tally.noThrow("createPhong(all coefficients 0), non-negative (" + edition.years() + ")",
                    () -> ShaderFactory.createPhong(s, amb, 0, 0, 0));
        return tally.verdict();
    }

    /** An accelerator that keeps what the reader adds, in order. */
    private static final class Collected extends Accelerator {
        final List<Obj> objects = new ArrayList<>();

        @Override
        public void add(final Obj obj) {
            objects.add(obj);
        }

        @Override
        public BBox bbox() {
            return objects.stream().map(Obj::bbox).reduce(BBox.EMPTY, BBox::surround);
        }

        @Override
        public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
            return Hit.No.get();
        }
    }

    private static final String SMALL_OBJ = """
            # two triangles, a normal and statements to skip
            o thing
            v 0 0 0
            v 1 0 0

            v 0 1 0
            v 0 0 1
            vn 0 0 1
            g group
            f 1 2 3
            # the second
            f 1 3 4
            """;

    /** Reads the two-triangle file with scale 2 and translate (1, 2, 3) and checks what arrived. */
    private static void checkRead(final Tally tally, final String how, final Collected into) {
        tally.that(into.objects.size() == 2, how + ": " + into.objects.size() + " objects added, expected 2");
        if (into.objects.size() != 2)
            return;
        tally.that(into.objects.get(0) instanceof StandardObj, how + ": the objects are not StandardObj");
        // Scaled first, then moved: (0,0,0), (1,0,0), (0,1,0) become (1,2,3), (3,2,3), (1,4,3).
        final BBox first = BBox.create(new Point(1, 2, 3), new Point(3, 4, 3));
        final BBox second = BBox.create(new Point(1, 2, 3), new Point(1, 4, 5));
        tally.that(into.objects.get(0).bbox().equals(first),
                how + ": first triangle's box " + into.objects.get(0).bbox() + ", expected " + first);
        tally.that(into.objects.get(1).bbox().equals(second),
                how + ": second triangle's box " + into.objects.get(1).bbox() + ", expected " + second);
        final Hit h = into.objects.get(0).hit(new Ray(new Point(1.5f, 2.5f, 0), Vec3.Z), null, 0, INF);
        tally.that(h.hits() && Math.abs(h.getParameter() - 3) < 1e-4, how + ": the first triangle is not where it belongs");
    }

    private static Verdict objReader(final Setup setup) throws Exception {
        final Tally tally = new Tally();
        final Path file = Files.createTempFile(setup.work(), "small", ".obj");
        Files.writeString(file, SMALL_OBJ, StandardCharsets.US_ASCII);
        final Vec3 move = new Vec3(1, 2, 3);
        final Collected fromFile = new Collected();
        OBJReader.read(file.toString(), fromFile, gray(), 2, move);
        checkRead(tally, "from a file", fromFile);
        final Collected fromStream = new Collected();
        try (InputStream in = new ByteArrayInputStream(SMALL_OBJ.getBytes(StandardCharsets.US_ASCII))) {
            OBJReader.read(in, fromStream, gray(), 2, move);
        }
        checkRead(tally, "from a stream", fromStream);
        final String missing = setup.work().resolve("no-such-model.obj").toString();
        tally.throwsOf(FileNotFoundException.class, "read(missing file)",
                () -> OBJReader.read(missing, new Collected(), gray(), 1, Vec3.ZERO));
        final Class<IllegalArgumentException> iae = IllegalArgumentException.class;
        final String f = file.toString();
        if (Edition.ofBvh() != Edition.EDITION_2015)
            nullStream(tally);
        tally.throwsOf(iae, "read(file, null accelerator, ...)", () -> OBJReader.read(f, null, gray(), 1, move));
        tally.throwsOf(iae, "read(file, acc, null shader, ...)", () -> OBJReader.read(f, new Collected(), null, 1, move));
        tally.throwsOf(iae, "read(file, ..., scale NaN, ...)",
                () -> OBJReader.read(f, new Collected(), gray(), Float.NaN, move));
        tally.throwsOf(iae, "read(file, ..., null translate)", () -> OBJReader.read(f, new Collected(), gray(), 1, null));
        tally.throwsOf(iae, "read(file, ..., infinite translate)",
                () -> OBJReader.read(f, new Collected(), gray(), 1, new Vec3(INF, 0, 0)));
        return tally.verdict();
    }

    /** read(InputStream) given null: the 2020 and 2023 Javadoc name it, the 2015 one does not. */
    private static void nullStream(final Tally tally) {
        tally.throwsOf(IllegalArgumentException.class, "read((InputStream) null, ...)",
                () -> OBJReader.read((InputStream) null, new Collected(), gray(), 1, new Vec3(1, 2, 3)));
    }

    /**
     * read(String) with a null or empty name, which the course hands out written; and for a solution
     * of the 2015 BVHBase, read(InputStream) given null.
     */
    private static Verdict objReaderFileName() {
        final Tally tally = new Tally();
        final Vec3 move = new Vec3(1, 2, 3);
        final Class<IllegalArgumentException> iae = IllegalArgumentException.class;
        tally.throwsOf(iae, "read((String) null, ...)", () -> OBJReader.read((String) null, new Collected(), gray(), 1, move));
        tally.throwsOf(iae, "read(\"\", ...)", () -> OBJReader.read("", new Collected(), gray(), 1, move));
        if (Edition.ofBvh() == Edition.EDITION_2015)
            nullStream(tally);
        return tally.verdict();
    }

    /** A sphere of radius 0.5 whose box minimum is the given point. */
    private static Obj sphereAtMin(final float x, final float y, final float z) {
        return new StandardObj(GeomFactory.createSphere(new Point(x + 0.5f, y + 0.5f, z + 0.5f), 0.5f), gray());
    }

    private static Verdict bvhParts() {
        final Tally tally = new Tally();
        final BVH bvh = new BVH();
        final Obj o1 = sphereAtMin(1, -2, 3), o2 = sphereAtMin(-4, 5, 0), o3 = sphereAtMin(2, 0, -6);
        bvh.add(o1);
        bvh.add(o2);
        bvh.add(o3);
        final Edition edition = Edition.ofBvh();
        if (edition != Edition.EDITION_2023) {
            final Pair<Point, Point> range = bvh.calculateMinMax();
            tally.that(range.a.equals(new Point(-4, -2, -6)) && range.b.equals(new Point(2, 5, 3)),
                    "calculateMinMax gives " + range.a + " … " + range.b
                            + ", expected the range of the boxes' minimum points (-4, -2, -6) … (2, 5, 3)");
        }
        if (edition != Edition.EDITION_2015) {
            final Point maxOfMins = bvh.calculateMaxOfMinPoints();
            tally.that(maxOfMins.equals(new Point(2, 5, 3)), "calculateMaxOfMinPoints gives " + maxOfMins
                    + ", expected the component-wise maximum of the boxes' minimum points (2, 5, 3)");
        }
        tally.that(bvh.bbox().equals(BBox.create(new Point(-4, -2, -6), new Point(3, 6, 4))),
                "the box after add is " + bvh.bbox() + ", expected the objects' boxes surrounded");
        tally.that(bvh.calculateSplitDimension(new Vec3(3, 1, 2)) == 0, "calculateSplitDimension(3, 1, 2) is not 0");
        tally.that(bvh.calculateSplitDimension(new Vec3(1, 3, 2)) == 1, "calculateSplitDimension(1, 3, 2) is not 1");
        tally.that(bvh.calculateSplitDimension(new Vec3(1, 2, 3)) == 2, "calculateSplitDimension(1, 2, 3) is not 2");
        final BVH a = new BVH(), b = new BVH();
        bvh.distributeObjects(a, b, 0, 1);
        tally.that(a.getObjects().size() == 1 && a.getObjects().get(0) == o2,
                "distributeObjects along x at 1: 'a' must hold exactly the object whose box minimum is below 1");
        tally.that(b.getObjects().size() == 2 && b.getObjects().contains(o1) && b.getObjects().contains(o3),
                "distributeObjects along x at 1: 'b' must hold the two others (a minimum of 1 is not below 1)");
        return tally.verdict();
    }

    private static List<Obj> randomSpheres(final int count, final long seed) {
        final SplittableRandom random = new SplittableRandom(seed);
        final List<Obj> objects = new ArrayList<>();
        for (int i = 0; i < count; i++)
            objects.add(new StandardObj(GeomFactory.createSphere(new Point((float) random.nextDouble(-20, 20),
                    (float) random.nextDouble(-20, 20), (float) random.nextDouble(-20, 20)),
                    (float) random.nextDouble(0.1, 1.5)), gray()));
        return objects;
    }

    /** The objects under a node: the leaves' objects, through every BVHBase child. */
    private static void leaves(final BVHBase node, final Map<Obj, Integer> found, final int depth) {
        if (depth > 10_000)
            throw new IllegalStateException("the tree is more than 10,000 levels deep or has a cycle");
        for (final Obj o : node.getObjects())
            if (o instanceof BVHBase)
                leaves((BVHBase) o, found, depth + 1);
            else
                found.merge(o, 1, Integer::sum);
    }

    private static Verdict bvhBuild() {
        final Tally tally = new Tally();
        final List<Obj> objects = randomSpheres(400, 13);
        final BVH bvh = new BVH();
        final SimpleAccelerator list = new SimpleAccelerator();
        objects.forEach(bvh::add);
        objects.forEach(list::add);
        bvh.buildBVH();
        final SplittableRandom random = new SplittableRandom(14);
        int differ = 0;
        final int rays = 2000;
        for (int i = 0; i < rays; i++) {
            final Point o = new Point((float) random.nextDouble(-30, 30), (float) random.nextDouble(-30, 30),
                    (float) random.nextDouble(-30, 30));
            final Vec3 d = new Point((float) random.nextDouble(-20, 20), (float) random.nextDouble(-20, 20),
                    (float) random.nextDouble(-20, 20)).sub(o).normalized();
            final Ray ray = new Ray(o, d);
            final Hit x = bvh.hit(ray, null, 0, INF), y = list.hit(ray, null, 0, INF);
            if (x == null) {
                tally.that(false, "BVH.hit returned null instead of a Hit (a miss is Hit.No.get())");
                return tally.verdict();
            }
            if (x.hits() != y.hits() || x.hits() && Math.abs(x.getParameter() - y.getParameter()) > 1e-4f)
                differ++;
        }
        tally.that(differ == 0, differ + " of " + rays + " rays find another nearest hit than a SimpleAccelerator");
        final BVH four = new BVH();
        final List<Obj> small = randomSpheres(BVHBase.THRESHOLD, 15);
        small.forEach(four::add);
        four.buildBVH();
        tally.that(four.getObjects().size() == BVHBase.THRESHOLD && four.getObjects().containsAll(small),
                "a node of THRESHOLD objects must stay a leaf holding them");
        return tally.verdict();
    }

    private static Verdict bvhStructure() {
        final Tally tally = new Tally();
        final List<Obj> objects = randomSpheres(400, 13);
        final BVH bvh = new BVH();
        objects.forEach(bvh::add);
        bvh.buildBVH();
        final List<Obj> top = bvh.getObjects();
        tally.that(top.size() == 2 && top.stream().allMatch(o -> o instanceof BVHBase),
                "after buildBVH a node of 400 objects holds " + top.size() + " objects, expected its two child BVHs");
        final Map<Obj, Integer> found = new IdentityHashMap<>();
        leaves(bvh, found, 0);
        tally.that(found.size() == objects.size() && found.values().stream().allMatch(n -> n == 1),
                found.size() + " of 400 objects are in the tree's leaves, or some more than once");
        return tally.verdict();
    }

    private static Verdict bvhEmpty() {
        final Tally tally = new Tally();
        final BVH empty = new BVH();
        empty.buildBVH();
        tally.that(!empty.hit(new Ray(Point.ORIGIN, Vec3.Z), null, 0, INF).hits(), "an empty BVH is hit");
        return tally.verdict();
    }

    private static Verdict bvhTermination() {
        final Tally tally = new Tally();
        final BVH one = new BVH();
        final Obj only = sphereAtMin(0, 0, 5);
        one.add(only);
        one.buildBVH();
        tally.that(one.getObjects().size() == 1 && one.getObjects().get(0) == only,
                "a BVH of one object must keep just it");
        tally.that(one.hit(new Ray(new Point(0.5f, 0.5f, 0), Vec3.Z), null, 0, INF).hits(), "a BVH of one object misses it");
        final BVH same = new BVH();
        for (int i = 0; i < 50; i++)
            same.add(sphereAtMin(1, 2, 3));
        same.buildBVH();
        final Map<Obj, Integer> found = new IdentityHashMap<>();
        leaves(same, found, 0);
        tally.that(found.size() == 50, "of 50 objects with the same box, " + found.size() + " are in the leaves");
        return tally.verdict();
    }

    /** A hit that has nothing but texture coordinates, for shaders that only read those. */
    private static Hit atUv(final float u, final float v) {
        return new Hit() {
            @Override
            public boolean hits() {
                return true;
            }

            @Override
            public float getParameter() {
                return 1;
            }

            @Override
            public Point getPoint() {
                return Point.ORIGIN;
            }

            @Override
            public Vec3 getNormal() {
                return Vec3.Y;
            }

            @Override
            public Vec2 getUV() {
                return new Vec2(u, v);
            }

            @Override
            public Obj get() {
                return null;
            }
        };
    }

    private static Verdict singleColorAndCheckerBoard() {
        final Tally tally = new Tally();
        final Scene empty = Scenes.withLight(new Point(0, 10, 0));
        final Trace trace = Trace.primary(empty, new Ray(Point.ORIGIN, Vec3.Z));
        final Color color = new Color(0.2f, 0.4f, 0.6f);
        tally.that(new SingleColor(color).shade(atUv(0.3f, 0.7f), trace).equals(color), "SingleColor shades another colour");
        final Shader board = ShaderFactory.createCheckerBoard(new SingleColor(Color.RED), new SingleColor(Color.BLUE), 2);
        // ⌊u/2⌋ + ⌊v/2⌋ even → a (red), odd → b (blue); negative coordinates round down.
        final float[][] cases = { { 0.5f, 0.5f, 0 }, { 2.5f, 0.5f, 1 }, { 0.5f, 2.5f, 1 }, { 2.5f, 2.5f, 0 },
                { -0.5f, 0.5f, 1 }, { -0.5f, -0.5f, 0 }, { 4.1f, 0, 0 }, { -2.5f, 3, 1 }, { 7.9f, -0.1f, 0 } };
        for (final float[] c : cases) {
            final Color got = board.shade(atUv(c[0], c[1]), trace);
            final Color expected = c[2] == 0 ? Color.RED : Color.BLUE;
            tally.that(got.equals(expected), "checkerboard (scale 2) at UV (" + c[0] + ", " + c[1] + ") is " + got
                    + ", expected " + (c[2] == 0 ? "a" : "b"));
        }
        return tally.verdict();
    }

    /** The Phong formula in double for one light that reaches the point. */
    private static double[] phongLit(final Color inner, final Color ambient, final float kd, final float ks,
            final float shininess, final Color light, final Hit h, final Ray ray, final Point lightAt) {
        final Vec3 n = h.getNormal(), l = lightAt.sub(h.getPoint()).normalized();
        final Vec3 r = ray.dir().reflect(n);
        final double cos = n.dot(l), spec = Math.pow(Math.max(0, r.dot(l)), shininess);
        final double[] c = new double[3];
        for (int i = 0; i < 3; i++)
            c[i] = ambient.get(i) + light.get(i) * inner.get(i) * kd * cos + light.get(i) * ks * spec;
        return c;
    }

    private static void colour(final Tally tally, final String what, final double[] expected, final Color got) {
        boolean ok = true;
        for (int i = 0; i < 3; i++)
            ok &= Math.abs(Math.min(1, expected[i]) - got.get(i)) <= 2e-3;
        tally.that(ok, what + ": " + got + ", expected (" + String.format(java.util.Locale.ROOT, "%.4f, %.4f, %.4f",
                expected[0], expected[1], expected[2]) + ")");
    }

    private static Verdict phong() {
        final Tally tally = new Tally();
        final Color inner = new Color(0.8f, 0.6f, 0.4f), ambient = new Color(0.1f, 0.05f, 0.02f);
        final Color light = new Color(0.9f, 0.8f, 0.7f);
        final float kd = 0.5f, ks = 0.3f, shininess = 8;
        final Shader phong = ShaderFactory.createPhong(new SingleColor(inner), ambient, kd, ks, shininess);
        final Obj floor = new StandardObj(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN), phong);
        final Point from = new Point(-1, 4, -3);
        final Ray ray = new Ray(from, new Point(0.5f, 0, 0.5f).sub(from).normalized());
        final double[] ambientOnly = { ambient.get(0), ambient.get(1), ambient.get(2) };

        final Point lit = new Point(3, 10, -2);
        final Scene scene = Scenes.of(lit, light, floor);
        final Hit h = scene.hit(ray);
        tally.that(h.hits(), "the ray misses the lit plane");
        if (!h.hits())
            return tally.verdict();
        colour(tally, "one light in front", phongLit(inner, ambient, kd, ks, shininess, light, h, ray, lit),
                Trace.primary(scene, ray).shade());
        colour(tally, "the light behind the surface", ambientOnly,
                Trace.primary(Scenes.of(new Point(3, -10, -2), light, floor), ray).shade());
        final Obj blocker = new StandardObj(GeomFactory.createSphere(h.getPoint().add(lit.sub(h.getPoint()).scale(0.5f)),
                1), new SingleColor(Color.RED));
        colour(tally, "an object between the point and the light", ambientOnly,
                Trace.primary(Scenes.of(lit, light, floor, blocker), ray).shade());
        final Obj beyond = new StandardObj(GeomFactory.createSphere(lit.add(lit.sub(h.getPoint()).normalized().scale(3)),
                1), new SingleColor(Color.RED));
        colour(tally, "an object beyond the light", phongLit(inner, ambient, kd, ks, shininess, light, h, ray, lit),
                Trace.primary(Scenes.of(lit, light, floor, beyond), ray).shade());
        // 2015–2021's createPhong asks for positive parts, so only 2023–2024's accepts 0.
        if (Edition.ofBvh() != Edition.EDITION_2015) {
            final Shader none = ShaderFactory.createPhong(new SingleColor(inner), ambient, 0, 0, 1);
            colour(tally, "diffuse and specular 0", ambientOnly, Trace.primary(Scenes.of(lit, light,
                    new StandardObj(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN), none)), ray).shade());
        }
        return tally.verdict();
    }
}
