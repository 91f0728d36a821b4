package raytracer.scene.file;

import raytracer.core.Shader;
import raytracer.math.Color;
import raytracer.shade.ShaderFactory;

/**
 * {@code phong: { inner, ambient, diffuse, specular, shininess }}: the course's Phong over an inner
 * material, lit by the scene's lights; ambient defaults to black, diffuse to 1, specular to 0,
 * shininess to 1.
 */
final class PhongMaterial implements MaterialKind {

    @Override
    public String key() {
        return "phong";
    }

    @Override
    public String example() {
        return "{ phong: { inner: { color: [0, 0, 1] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.4, specular: 1,"
                + " shininess: 15 } }";
    }

    @Override
    public Shader read(final Section m, final SceneMaterials materials) {
        final Section p = m.section("phong", "inner", "ambient", "diffuse", "specular", "shininess");
        final Shader shader = ShaderFactory.createPhong(materials.material(p, "inner"),
                p.has("ambient") ? p.color("ambient") : Color.BLACK, p.number("diffuse", 1), p.number("specular", 0),
                p.number("shininess", 1));
        p.done();
        return shader;
    }
}
