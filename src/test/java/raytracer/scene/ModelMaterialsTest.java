package raytracer.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.FileNotFoundException;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.CRC32;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.core.Shader;
import raytracer.math.Color;
import raytracer.math.Vec3;
import raytracer.obj.ObjSyntaxException;
import raytracer.primitive.FaceMaterials;
import raytracer.shade.SingleColor;
import raytracer.shade.Texture;

@Tag("project")
class ModelMaterialsTest {

    private static final Shader DEFAULT = new SingleColor(Color.GRAY);

    @TempDir
    Path dir;

    private ModelMaterials read(final Path obj) throws FileNotFoundException {
        final ModelSource model = ModelSource.file(obj.toString());
        return model.materials(model.mesh(1, Vec3.ZERO).materials(), DEFAULT);
    }

    @Test
    void read_theQuadsLibrary_givesEachTriangleItsMaterial() throws IOException {
        final ModelMaterials m = read(TexturedQuad.withMaterials(dir));

        assertInstanceOf(Texture.class, m.of(0));
        assertEquals(Color.BLUE, m.of(1).shade(null, null));
        assertInstanceOf(FaceMaterials.class, m.shader());
        assertEquals(List.of(), m.warnings());
    }

    @Test
    void read_oneMaterialForEveryFace_isThatMaterialAlone() throws IOException {
        TexturedQuad.withMaterials(dir);
        final Path obj = Files.writeString(dir.resolve("quad.obj"), Files.readString(dir.resolve("quad.obj"))
                .replace("usemtl blue\n", ""));

        assertInstanceOf(Texture.class, read(obj).shader());
    }

    @Test
    void read_missingLibrary_warnsNamingItAndShadesTheDefault() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.delete(dir.resolve("quad.mtl"));

        final ModelMaterials m = read(obj);

        assertEquals(List.of(obj + ":1: the material library " + dir.resolve("quad.mtl")
                + " does not exist; the model renders in the default colour"), m.warnings());
        assertSame(DEFAULT, m.shader());
    }

    @Test
    void read_missingTexture_warnsNamingItAndShadesThatMaterialTheDefault() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.delete(dir.resolve("quad.png"));

        final ModelMaterials m = read(obj);

        assertEquals(List.of(dir.resolve("quad.mtl") + ":3: the texture quad.png of material 'textured' does not exist;"
                + " the material renders in the default colour"), m.warnings());
        assertSame(DEFAULT, m.of(0));
        assertEquals(Color.BLUE, m.of(1).shade(null, null));
    }

    @Test
    void read_textureBesideTheLibraryWrittenAsAnotherMachinesPath_isFoundByItsName() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.writeString(dir.resolve("quad.mtl"), "newmtl textured\nillum 0\nmap_Kd C:\\Users\\someone\\quad.png\n");

        assertInstanceOf(Texture.class, read(obj).of(0));
    }

    @Test
    void read_materialTheLibraryLacks_warnsNamingTheUse() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.writeString(obj, Files.readString(obj).replace("usemtl blue", "usemtl bleu"));

        final ModelMaterials m = read(obj);

        assertEquals(List.of(obj + ":10: usemtl 'bleu' names no material of " + dir.resolve("quad.mtl")
                + "; its faces render in the default colour"), m.warnings());
        assertSame(DEFAULT, m.of(1));
    }

    @Test
    void read_usemtlWithoutALibrary_warnsOnce() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.writeString(obj, Files.readString(obj).replace("mtllib quad.mtl\n", ""));

        final List<String> warnings = read(obj).warnings();

        assertEquals(1, warnings.size(), warnings.toString());
        assertTrue(warnings.get(0).contains("the file names no material library (mtllib)"), warnings.get(0));
    }

    @Test
    void read_transparentAndLeftOut_areWarnedOfNamingTheLibrary() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.writeString(dir.resolve("quad.mtl"), "newmtl textured\nKd 1 0 0\nd 0.5\nNi 1.5\nnewmtl blue\n");

        assertEquals(List.of(dir.resolve("quad.mtl") + ": ignored 1 Ni (only Kd, Ka, Ks, Ns, d, illum and map_Kd's image "
                + "are rendered)", dir.resolve("quad.mtl") + ":1: material 'textured' is transparent (d 0.5), which is "
                + "not rendered: it renders opaque"), read(obj).warnings());
    }

    @Test
    void read_brokenLibrary_isAnErrorNamingItsLine() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.writeString(dir.resolve("quad.mtl"), "newmtl textured\nKd 1 zero 0\n");

        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class, () -> read(obj));

        assertTrue(e.getMessage().startsWith(dir.resolve("quad.mtl") + ":2: \"zero\" is not a number"), e.getMessage());
    }

    @Test
    void read_modelWithoutMaterials_isTheDefaultEverywhere() throws IOException {
        final Path obj = TexturedQuad.model(dir);

        assertSame(DEFAULT, read(obj).shader());
    }

    @Test
    void read_textureThatIsADirectory_warnsSo() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.delete(dir.resolve("quad.png"));
        Files.createDirectory(dir.resolve("quad.png"));

        assertEquals(List.of(dir.resolve("quad.mtl") + ":3: the texture quad.png of material 'textured' is a directory, "
                + "not an image; the material renders in the default colour"), read(obj).warnings());
    }

    @Test
    void read_textureTooLarge_warnsWithItsSize() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        // A PNG header of 10000 × 10000 pixels: refused before its pixels are read.
        final ByteBuffer header = ByteBuffer.allocate(33).put(new byte[] { (byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a,
                '\n' }).putInt(13).put("IHDR".getBytes(StandardCharsets.US_ASCII)).putInt(10000).putInt(10000)
                .put(new byte[] { 8, 2, 0, 0, 0 });
        final CRC32 crc = new CRC32();
        crc.update(header.array(), 12, 17);
        Files.write(dir.resolve("quad.png"), ByteBuffer.allocate(37).put(header.array()).putInt((int) crc.getValue())
                .array());

        assertEquals(List.of(dir.resolve("quad.mtl") + ":3: the texture quad.png of material 'textured' is 10000x10000, "
                + "more texels than a texture may have (8192x8192); the material renders in the default colour"),
                read(obj).warnings());
    }

    @Test
    void read_manyTexturesMissing_listsThreeAndCountsTheRest() throws IOException {
        final StringBuilder mtl = new StringBuilder(), obj = new StringBuilder("mtllib many.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
        for (int i = 0; i < 5; i++) {
            mtl.append("newmtl m").append(i).append("\nmap_Kd gone").append(i).append(".png\n");
            obj.append("usemtl m").append(i).append("\nf 1 2 3\n");
        }
        Files.writeString(dir.resolve("many.mtl"), mtl);
        final Path file = Files.writeString(dir.resolve("many.obj"), obj);

        final List<String> warnings = read(file).warnings();

        assertEquals(4, warnings.size(), warnings.toString());
        assertEquals(file + ": 2 more textures are missing too", warnings.get(3));
    }

    @Test
    void read_mtllibWithoutAName_readsNoLibrary() throws IOException {
        final Path obj = TexturedQuad.withMaterials(dir);
        Files.writeString(obj, Files.readString(obj).replace("mtllib quad.mtl", "mtllib"));

        final ModelMaterials m = read(obj);

        assertEquals(List.of(obj + ":8: usemtl 'textured' names no material of a library; its faces render in the "
                + "default colour", obj + ":10: usemtl 'blue' names no material of a library; its faces render in the "
                + "default colour"), m.warnings());
        assertSame(DEFAULT, m.shader());
    }
}
