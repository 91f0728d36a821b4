package raytracer.check.course;

import static raytracer.check.course.BehaviourChecks.INF;
import static raytracer.check.course.BehaviourChecks.gray;

import java.util.List;
import java.util.Locale;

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

    /** Phong's three terms for one light that reaches the point, each in double, per channel. */
    private record Terms(double[] ambient, double[] diffuse, double[] specular, double[] specularFlipped) {

        static Terms of(final Color inner, final Color ambient, final float kd, final float ks, final float shininess,
                final Color light, final Hit h, final Ray ray, final Point lightAt) {
            final Vec3 n = h.getNormal(), l = lightAt.sub(h.getPoint()).normalized();
            final double rl = ray.dir().reflect(n).dot(l), cos = n.dot(l);
            final double spec = Math.pow(Math.max(0, rl), shininess), flipped = Math.pow(Math.max(0, -rl), shininess);
            final double[] a = new double[3], d = new double[3], sp = new double[3], fl = new double[3];
            for (int i = 0; i < 3; i++) {
                a[i] = ambient.get(i);
                d[i] = light.get(i) * inner.get(i) * kd * cos;
                sp[i] = light.get(i) * ks * spec;
                fl[i] = light.get(i) * ks * flipped;
            }
            return new Terms(a, d, sp, fl);
        }

        static double[] sum(final double[]... parts) {
            final double[] c = new double[3];
            for (final double[] p : parts)
                for (int i = 0; i < 3; i++)
                    c[i] += p[i];
            return c;
        }
    }

    /** A known slip and the colour it shades. */
    private record Slip(String what, double[] colour) {
    }

    private static boolean near(final double[] expected, final Color got) {
        for (int i = 0; i < 3; i++)
            if (Math.abs(Math.min(1, expected[i]) - got.get(i)) > 2e-3)
                return false;
        return true;
    }

    private static String rgb(final double[] c) {
        return String.format(Locale.ROOT, "(%.4f, %.4f, %.4f)", c[0], c[1], c[2]);
    }

    /**
     * A case of Phong: the colour it shades against the expected one, named by the term the case isolates;
     * when it is off and matches a known slip instead (a term left out, the specular reflection turned
     * the wrong way), that slip is named.
     */
    private static void phongCase(final Tally tally, final String term, final String what, final double[] expected,
            final Color got, final List<Slip> slips) {
        if (near(expected, got)) {
            tally.that(true, what);
            return;
        }
        String slip = "";
        for (final Slip e : slips)
            if (near(e.colour(), got)) {
                slip = ": it matches " + e.what();
                break;
            }
        tally.that(false, "the " + term + " is off (" + what + "): " + rgb(new double[] { got.get(0), got.get(1), got.get(2) })
                + ", expected " + rgb(expected) + slip);
    }

    static Verdict phong() {
        final Tally tally = new Tally();
        final Color inner = new Color(0.8f, 0.6f, 0.4f), ambient = new Color(0.1f, 0.05f, 0.02f);
        final Color light = new Color(0.9f, 0.8f, 0.7f);
        final float kd = 0.5f, ks = 0.3f, shininess = 8;
        final Point from = new Point(-1, 4, -3);
        final Ray ray = new Ray(from, new Point(0.5f, 0, 0.5f).sub(from).normalized());
        final Point lit = new Point(3, 10, -2);
        final Scene scene = Scenes.of(lit, light, floor(ShaderFactory.createPhong(new SingleColor(inner), ambient, kd, ks,
                shininess)));
        final Hit h = scene.hit(ray);
        tally.that(h.hits(), "the ray misses the lit plane");
        if (!h.hits())
            return tally.verdict();
        final Terms t = Terms.of(inner, ambient, kd, ks, shininess, light, h, ray, lit);
        final double[] zero = new double[3];

        phongCase(tally, "ambient term", "the light behind the surface, so ambient alone", t.ambient(),
                shade(lit(new Point(3, -10, -2), light, inner, ambient, kd, ks, shininess), ray),
                List.of(new Slip("no light at all (the ambient term left out)", zero)));
        phongCase(tally, "diffuse term", "specular 0, so ambient and diffuse",
                Terms.sum(t.ambient(), t.diffuse()), shade(lit(lit, light, inner, ambient, kd, 0, shininess), ray),
                List.of(new Slip("ambient alone (the diffuse term left out)", t.ambient()),
                        new Slip("the diffuse term without the surface's colour", Terms.sum(t.ambient(),
                                Terms.of(Color.WHITE, ambient, kd, 0, shininess, light, h, ray, lit).diffuse()))));
        phongCase(tally, "specular term", "diffuse 0, so ambient and specular", Terms.sum(t.ambient(), t.specular()),
                shade(lit(lit, light, inner, ambient, 0, ks, shininess), ray),
                List.of(new Slip("the reflection turned the wrong way (max(0, -r·l) in place of max(0, r·l))",
                        Terms.sum(t.ambient(), t.specularFlipped())),
                        new Slip("ambient alone (the specular term left out)", t.ambient())));
        phongCase(tally, "sum of the terms", "one light in front, all three terms",
                Terms.sum(t.ambient(), t.diffuse(), t.specular()), Trace.primary(scene, ray).shade(),
                // The turned reflection first: where it gives no highlight, it is the likelier slip of the two.
                List.of(new Slip("the reflection turned the wrong way",
                        Terms.sum(t.ambient(), t.diffuse(), t.specularFlipped())),
                        new Slip("ambient and diffuse (the specular term left out)", Terms.sum(t.ambient(), t.diffuse()))));
        final Shader phong = ShaderFactory.createPhong(new SingleColor(inner), ambient, kd, ks, shininess);
        final Obj blocker = new StandardObj(GeomFactory.createSphere(h.getPoint().add(lit.sub(h.getPoint()).scale(0.5f)),
                1), new SingleColor(Color.RED));
        phongCase(tally, "shadow", "an object between the point and the light, so ambient alone", t.ambient(),
                Trace.primary(Scenes.of(lit, light, floor(phong), blocker), ray).shade(),
                List.of(new Slip("the light not blocked (no shadow ray, or one that misses the object)",
                        Terms.sum(t.ambient(), t.diffuse(), t.specular()))));
        // Specular 0, so that the case tells the shadow apart from the highlight.
        final Obj beyond = new StandardObj(GeomFactory.createSphere(lit.add(lit.sub(h.getPoint()).normalized().scale(3)),
                1), new SingleColor(Color.RED));
        phongCase(tally, "shadow", "an object beyond the light, which must not block it (specular 0)",
                Terms.sum(t.ambient(), t.diffuse()), Trace.primary(Scenes.of(lit, light,
                        floor(ShaderFactory.createPhong(new SingleColor(inner), ambient, kd, 0, shininess)), beyond), ray)
                        .shade(),
                List.of(new Slip("ambient alone (the shadow ray does not stop at the light)", t.ambient())));
        // 2015–2021's createPhong asks for positive parts, so only 2023–2024's accepts 0.
        if (Edition.ofBvh() != Edition.EDITION_2015)
            phongCase(tally, "sum of the terms", "diffuse and specular 0, so ambient alone", t.ambient(),
                    shade(lit(lit, light, inner, ambient, 0, 0, 1), ray), List.of());
        return tally.verdict();
    }

    /** The floor plane y = 0 with the shader. */
    private static Obj floor(final Shader shader) {
        return new StandardObj(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN), shader);
    }

    /** The floor with a Phong of these parts, lit by one light. */
    private static Scene lit(final Point lightAt, final Color light, final Color inner,
            final Color ambient, final float kd, final float ks, final float shininess) {
        return Scenes.of(lightAt, light, floor(ShaderFactory.createPhong(new SingleColor(inner), ambient, kd, ks, shininess)));
    }

    private static Color shade(final Scene scene, final Ray ray) {
        return Trace.primary(scene, ray).shade();
    }
}
