package raytracer.scene.file;

import raytracer.core.Shader;
import raytracer.shade.SingleColor;

/** {@code color: [r, g, b]}: the course's SingleColor, the same colour everywhere, unlit. */
final class ColorMaterial implements MaterialKind {

    @Override
    public String key() {
        return "color";
    }

    @Override
    public String example() {
        return "{ color: [1, 1, 0] }";
    }

    @Override
    public Shader read(final Section m, final SceneMaterials materials) {
        return new SingleColor(m.color("color"));
    }
}
