package raytracer.scene.file;

import raytracer.core.Shader;
import raytracer.shade.ShaderFactory;

/** {@code checkerboard: { a, b, scale }}: the course's CheckerBoard of two materials, unlit. */
final class CheckerboardMaterial implements MaterialKind {

    @Override
    public String key() {
        return "checkerboard";
    }

    @Override
    public String example() {
        return "{ checkerboard: { a: black, b: { color: [1, 0, 0] }, scale: 0.5 } }";
    }

    @Override
    public Shader read(final Section m, final SceneMaterials materials) {
        final Section c = m.section("checkerboard", "a", "b", "scale");
        final Shader shader = ShaderFactory.createCheckerBoard(materials.material(c, "a"), materials.material(c, "b"),
                c.number("scale", 1));
        c.done();
        return shader;
    }
}
