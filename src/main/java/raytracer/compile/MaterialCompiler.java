package raytracer.compile;

import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

import raytracer.core.Shader;
import raytracer.engine.Materials;
import raytracer.image.TextureImage;
import raytracer.math.Color;
import raytracer.provenance.Own;
import raytracer.shade.CompilableShader;

/**
 * Turns the course's shaders into engine materials: SingleColor, CheckerBoard, Phong, textures and
 * a mesh's face materials, nested in any way, each shader object compiled once. A shader the engine cannot evaluate exactly becomes a
 * foreign material, and so does everything that contains it: a class that is not the project's own
 * ({@link Own}: a user's, or a subclass of the project's), and Phong when the scene has lights the
 * engine does not know.
 */
final class MaterialCompiler implements CompilableShader.Parts<Integer> {

    private final Materials materials = new Materials();
    private final Map<Shader, Integer> compiled = new IdentityHashMap<>();
    private final boolean lightsKnown;
    private int foreign = -1;

    MaterialCompiler(final boolean lightsKnown) {
        this.lightsKnown = lightsKnown;
    }

    Materials materials() {
        return materials;
    }

    /** The material of a shader. */
    int of(final Shader shader) {
        final Integer known = compiled.get(shader);
        if (known != null)
            return known;
        final int m = shader instanceof CompilableShader && Own.is(shader)
                ? ((CompilableShader) shader).describe(this)
                : foreign();
        compiled.put(shader, m);
        return m;
    }

    /** The material of whatever the engine cannot shade. */
    int foreign() {
        if (foreign < 0)
            foreign = materials.foreign();
        return foreign;
    }

    @Override
    public Integer color(final Color color) {
        return materials.color(color.x(), color.y(), color.z());
    }

    @Override
    public Integer checkerBoard(final Shader a, final Shader b, final float scale) {
        return materials.checkerBoard(of(a), of(b), scale);
    }

    @Override
    public Integer phong(final Shader inner, final Color ambient, final float diffuse, final float specular,
            final float shininess) {
        final int in = of(inner);
        return lightsKnown ? materials.phong(in, ambient.x(), ambient.y(), ambient.z(), diffuse, specular, shininess)
                : foreign();
    }

    @Override
    public Integer texture(final TextureImage image, final Color tint) {
        return materials.texture(image.texels(), image.width(), image.height(), tint.x(), tint.y(), tint.z());
    }

    @Override
    public Integer byTriangle(final List<Shader> shaders, final int[] ofTriangle) {
        final int[] compiled = new int[shaders.size()];
        for (int i = 0; i < compiled.length; i++)
            compiled[i] = of(shaders.get(i));
        final int[] material = new int[ofTriangle.length];
        for (int t = 0; t < material.length; t++)
            material[t] = compiled[ofTriangle[t]];
        return materials.byTriangle(material);
    }
}
