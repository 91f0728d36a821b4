package raytracer.shade;

import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;

/**
 * Phong as the course's text writes it, with nothing but the course API: the shadow ray starts at
 * hit.getPoint() and a light counts when nothing is hit before it.
 */
class Phong implements Shader {

    private final Shader inner;
    private final Color ambient;
    private final float diffuse, specular, shininess;

    Phong(final Shader inner, final Color ambient, final float diffuse, final float specular, final float shininess) {
        this.inner = inner;
        this.ambient = ambient;
        this.diffuse = diffuse;
        this.specular = specular;
        this.shininess = shininess;
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        final Point p = hit.getPoint();
        final Vec3 n = hit.getNormal();
        final Vec3 r = trace.getRay().dir().reflect(n);
        final Color sub = inner.shade(hit, trace);
        Color result = ambient;
        for (final LightSource light : trace.getScene().getLightSources()) {
            final Vec3 toLight = light.getLocation().sub(p);
            final Vec3 l = toLight.normalized();
            if (n.dot(l) <= 0)
                continue;
            final Hit blocker = trace.spawn(p, l).getHit();
            if (blocker.hits() && blocker.getParameter() < toLight.norm())
                continue;
            final Color c = light.getColor();
            result = result.add(c.mul(sub).scale(diffuse * Math.max(0, n.dot(l))));
            result = result.add(c.scale(specular * (float) Math.pow(Math.max(0, r.dot(l)), shininess)));
        }
        return result;
    }
}
