package raytracer.shade;

import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.math.Color;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * Phong shading: ambient + Σ over the lights L in front of the surface (n·l > 0) and not blocked
 * of (c_L * c_inner)·k_d·(n·l) + c_L·k_s·max(0, r·l)^shininess, where l is the unit vector to the
 * light and r the viewing direction mirrored at the normal n. Lights have no fall-off.
 */
class Phong implements Shader {

    private final Shader inner;
    private final Color ambient;
    private final float diffuse, specular, shininess;

    Phong(final Shader inner, final Color ambient, final float diffuse, final float specular,
            final float shininess) {
        this.inner = inner;
        this.ambient = ambient;
        this.diffuse = diffuse;
        this.specular = specular;
        this.shininess = shininess;
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        final Color base = inner.shade(hit, trace);
        final Point p = hit.getPoint();
        final Vec3 n = hit.getNormal();
        final Vec3 error = hit.getPointError();
        final Vec3 r = trace.getRay().dir().reflect(n);
        Color c = ambient;
        for (final LightSource light : trace.getScene().getLightSources()) {
            final Vec3 toLight = light.getLocation().sub(p);
            final Vec3 l = toLight.normalized();
            final float cos = n.dot(l);
            if (!(cos > 0) || blocked(trace, FloatError.offsetOrigin(p, error, n, l), light.getLocation(), l))
                continue;
            final Color lc = light.getColor();
            final float highlight = (float) Math.pow(Math.max(0, r.dot(l)), shininess);
            c = c.add(lc.mul(base).scale(diffuse * cos)).add(lc.scale(specular * highlight));
        }
        return c;
    }

    /** Whether something lies between the shadow ray's origin, just off the surface, and the light. */
    private static boolean blocked(final Trace trace, final Point origin, final Point light, final Vec3 l) {
        final Hit h = trace.getScene().hit(new Ray(origin, l));
        return h.hits() && h.getParameter() < light.sub(origin).norm();
    }

    @Override
    public String toString() {
        return "Phong[" + inner + ", ambient " + ambient + ", kd " + diffuse + ", ks " + specular
                + ", shininess " + shininess + "]";
    }
}
