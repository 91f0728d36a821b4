package raytracer.scene;

import raytracer.core.Shader;
import raytracer.image.TextureImage;
import raytracer.math.Color;
import raytracer.obj.MtlParser;
import raytracer.shade.ShaderFactory;
import raytracer.shade.SingleColor;
import raytracer.shade.Texture;

/**
 * An MTL material as the project's Phong: its colour Kd (white where it gives none), or its map_Kd
 * image times Kd, lit with diffuse 1, specular the mean of Ks's channels (the project's Phong has one
 * specular factor, which takes the light's colour), shininess Ns (1 where it gives none; Ns 0, which
 * would spread the highlight evenly over the whole lit side and which exporters such as Meshlab
 * write for no shininess at all, is no highlight, as Blender reads it: fully rough), and
 * ambient Ka (white where it gives none) under the course scene's ambient light of 0.05, the same
 * for every material (most exporters write Ka 1 1 1, which is not a colour to add in full). illum 0
 * is the colour alone, unlit; illum 1 has no specular term. Transparency (d below 1) is not
 * rendered.
 */
final class MtlShaders {

    /** The course scene's ambient light, white at 5 %: what Ka is taken to reflect. */
    static final float AMBIENT_LIGHT = 0.05f;

    private MtlShaders() {
    }

    /** The shader of the material, textured with image (null: its Kd alone). */
    static Shader of(final MtlParser.Material m, final TextureImage image) {
        final Color kd = m.kd() == null ? Color.WHITE : color(m.kd());
        final Shader colour = image == null ? new SingleColor(kd) : new Texture(image, kd);
        if (m.illum() == 0)
            return colour;
        final float[] ka = m.ka() == null ? new float[] { 1, 1, 1 } : m.ka();
        final Color ambient = new Color(AMBIENT_LIGHT * ka[0], AMBIENT_LIGHT * ka[1], AMBIENT_LIGHT * ka[2]);
        final float specular = m.illum() == 1 || m.ks() == null || m.ns() == 0 ? 0
                : (m.ks()[0] + m.ks()[1] + m.ks()[2]) / 3;
        return ShaderFactory.createPhong(colour, ambient, 1, specular, Float.isNaN(m.ns()) ? 1 : m.ns());
    }

    private static Color color(final float[] c) {
        return new Color(c[0], c[1], c[2]);
    }
}
