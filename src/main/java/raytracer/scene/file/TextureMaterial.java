package raytracer.scene.file;

import raytracer.core.Shader;
import raytracer.math.Color;
import raytracer.shade.Texture;

/**
 * {@code texture: { file: image.png }}: an image (PNG or JPEG, relative to the scene file) laid on
 * the shape by its texture coordinates, a mesh's {@code vt} where its file has them; repeated, and
 * interpolated between texels. Unlit, as {@code color} is: wrap it in {@code phong} for light.
 */
final class TextureMaterial implements MaterialKind {

    @Override
    public String key() {
        return "texture";
    }

    @Override
    public String example() {
        return "{ texture: { file: texture.png } }";
    }

    @Override
    public Shader read(final Section m, final SceneMaterials materials) {
        final Section t = m.section("texture", "file");
        final Shader shader = new Texture(materials.image(t, "file"), Color.WHITE);
        t.done();
        return shader;
    }
}
