package raytracer.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Shader;
import raytracer.image.TextureImage;
import raytracer.math.Color;
import raytracer.obj.MaterialUse;
import raytracer.obj.MtlParser;
import raytracer.shade.CompilableShader;

@Tag("project")
class MtlShadersTest {

    /** What a shader is made of, written out. */
    private static final class Described implements CompilableShader.Parts<String> {
        @Override
        public String color(final Color color) {
            return "color " + color;
        }

        @Override
        public String checkerBoard(final Shader a, final Shader b, final float scale) {
            return "checkerboard";
        }

        @Override
        public String phong(final Shader inner, final Color ambient, final float diffuse, final float specular,
                final float shininess) {
            return "phong(" + ((CompilableShader) inner).describe(this) + ", ambient " + ambient + ", " + diffuse + ", "
                    + specular + ", " + shininess + ")";
        }

        @Override
        public String texture(final TextureImage image, final Color tint) {
            return "texture " + image.name() + " tint " + tint;
        }

        @Override
        public String byTriangle(final List<Shader> shaders, final int[] ofTriangle) {
            return "by triangle";
        }
    }

    private static String described(final MtlParser.Material m, final TextureImage image) {
        return ((CompilableShader) MtlShaders.of(m, image)).describe(new Described());
    }

    private static MtlParser.Material material(final float[] kd, final float[] ka, final float[] ks, final float ns,
            final int illum) {
        return new MtlParser.Material("m", 1, kd, ka, ks, ns, 1, illum, null);
    }

    @Test
    void of_phongMaterial_isKdLitWithKsMeanNsAndKaUnderTheAmbientLight() {
        assertEquals("phong(color " + new Color(0.8f, 0, 0) + ", ambient " + new Color(0.05f, 0.025f, 0) + ", 1.0, "
                + (0.2f + 0.4f + 0.6f) / 3 + ", 96.0)", described(material(new float[] { 0.8f, 0, 0 },
                        new float[] { 1, 0.5f, 0 }, new float[] { 0.2f, 0.4f, 0.6f }, 96, 2), null));
    }

    @Test
    void of_absentValues_areWhiteNoSpecularShininess1AndTheCoursesAmbient() {
        assertEquals("phong(color " + Color.WHITE + ", ambient " + new Color(0.05f, 0.05f, 0.05f) + ", 1.0, 0.0, 1.0)",
                described(material(null, null, null, Float.NaN, -1), null));
    }

    @Test
    void of_illum1_hasNoSpecularTerm() {
        assertEquals("phong(color " + Color.WHITE + ", ambient " + new Color(0.05f, 0.05f, 0.05f) + ", 1.0, 0.0, 50.0)",
                described(material(null, null, new float[] { 1, 1, 1 }, 50, 1), null));
    }

    @Test
    void of_shininess0_hasNoHighlight() {
        assertEquals("phong(color " + Color.WHITE + ", ambient " + new Color(0.01f, 0.01f, 0.01f) + ", 1.0, 0.0, 0.0)",
                described(material(null, new float[] { 0.2f, 0.2f, 0.2f }, new float[] { 1, 1, 1 }, 0, 2), null));
    }

    @Test
    void of_illum0_isTheColourAloneUnlit() {
        assertEquals("color " + Color.BLUE, described(material(new float[] { 0, 0, 1 }, null, null, 10, 0), null));
    }

    @Test
    void of_texture_isTheImageTintedByKd() {
        final TextureImage image = new TextureImage("t.png", 1, 1, new int[] { 0x808080 });
        final MtlParser.Material m = new MtlParser.Material("m", 1, new float[] { 1, 0.5f, 1 }, null, null, Float.NaN, 1, 0,
                new MaterialUse.Named("t.png", 2));

        assertEquals("texture t.png tint " + new Color(1, 0.5f, 1), described(m, image));
    }
}
