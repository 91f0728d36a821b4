package raytracer.shade;

import raytracer.core.Hit;
import raytracer.core.LightSource;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.kernel.ShadingKernel;
import raytracer.math.Color;
import raytracer.math.FloatError;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * Phong shading: ambient + Σ over the lights L in front of the surface (n·l > 0) and not blocked
 * of (c_L * c_inner)·k_d·(n·l) + c_L·k_s·max(0, r·l)^shininess, where l is the unit vector to the
 * light and r the viewing direction mirrored at the normal n. Lights have no fall-off. The terms are
 * {@link ShadingKernel#addPhongLight}, the engine's too.
 */
class Phong implements CompilableShader {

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
        // Without diffuse and specular terms the lights cannot change the colour: no shadow rays.
        if (diffuse == 0 && specular == 0)
            return ambient;
        final Color base = inner.shade(hit, trace);
        final Point p = hit.getSurfacePoint(), shadowFrom = hit.getShadowPoint();
        final Vec3 n = hit.getNormal(), surface = hit.getGeometricNormal();
        final Vec3 error = hit.getPointError();
        final Vec3 r = trace.getRay().dir().reflect(n);
        final Scene scene = trace.getScene();
        final float[] c = { ambient.x(), ambient.y(), ambient.z() };
        for (final LightSource light : scene.getLightSources()) {
            final Vec3 l = light.getLocation().sub(p).normalized();
            final float cos = n.dot(l);
            if (!(cos > 0))
                continue;
            final Point origin = FloatError.offsetOrigin(shadowFrom, error, surface, l);
            if (scene.occluded(new Ray(origin, l), light.getLocation().sub(origin).norm()))
                continue;
            final Color lc = light.getColor();
            ShadingKernel.addPhongLight(c, base.x(), base.y(), base.z(), lc.x(), lc.y(), lc.z(), diffuse * cos,
                    specular, shininess, r.dot(l));
        }
        return new Color(c[0], c[1], c[2]);
    }

    @Override
    public <T> T describe(final Parts<T> parts) {
        return parts.phong(inner, ambient, diffuse, specular, shininess);
    }

    @Override
    public String toString() {
        return "Phong[" + inner + ", ambient " + ambient + ", kd " + diffuse + ", ks " + specular
                + ", shininess " + shininess + "]";
    }
}
