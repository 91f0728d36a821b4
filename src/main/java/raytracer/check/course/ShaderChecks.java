package raytracer.check.course;

import static raytracer.check.course.BehaviourChecks.INF;
import static raytracer.check.course.BehaviourChecks.gray;

import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.core.def.StandardObj;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec2;
import raytracer.math.Vec3;
import raytracer.shade.ShaderFactory;
import raytracer.shade.SingleColor;

/**
 * The course's shaders against their formulas (single colour, checkerboard parity, Phong with its
 * light in front, behind, blocked and beyond an object) and ShaderFactory's exceptions.
 */
final class ShaderChecks {

    private ShaderChecks() {
    }

    static Verdict shaderFactoryErrors() {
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

    static Verdict singleColorAndCheckerBoard() {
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

    static Verdict phong() {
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
