package raytracer.scene;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import raytracer.image.Png;

/**
 * A model whose picture can be predicted: a 20 × 20 square in the plane z = 0, centred on the
 * origin, of two triangles split along the diagonal from its bottom-left to its top-right corner.
 * Every corner of a triangle has the same texture coordinates, so a triangle shows one texel of
 * the 2 × 2 image quad.png (red and green on top, blue and white below) exactly: the upper-left
 * triangle the red texel, the lower-right one the white. With quad.mtl, the upper-left triangle
 * has material "textured" (that image, unlit: illum 0) and the lower-right one "blue" (Kd 0 0 1,
 * unlit).
 */
public final class TexturedQuad {

    public static final int RED = 0xFF0000, GREEN = 0x00FF00, BLUE = 0x0000FF, WHITE = 0xFFFFFF;

    /** The square's vertices and texture coordinates, without its faces. */
    private static final String VERTICES = "v -10 -10 0\nv 10 -10 0\nv 10 10 0\nv -10 10 0\n"
            + "vt 0.25 0.75\nvt 0.75 0.25\n";

    private TexturedQuad() {
    }

    /** Writes quad.png into dir. */
    public static Path image(final Path dir) throws IOException {
        final Path png = dir.resolve("quad.png");
        Png.writeAtomically(new int[] { RED, GREEN, BLUE, WHITE }, 2, 2, png);
        return png;
    }

    /** Writes quad.obj, without materials of its own, into dir. */
    public static Path model(final Path dir) throws IOException {
        return Files.writeString(dir.resolve("quad.obj"), VERTICES + "f 1/1 3/1 4/1\nf 1/2 2/2 3/2\n");
    }

    /** Writes quad.obj naming quad.mtl, quad.mtl and quad.png into dir. */
    public static Path withMaterials(final Path dir) throws IOException {
        image(dir);
        Files.writeString(dir.resolve("quad.mtl"), "newmtl textured\nillum 0\nmap_Kd quad.png\n\n"
                + "newmtl blue\nKd 0 0 1\nillum 0\n");
        return Files.writeString(dir.resolve("quad.obj"), "mtllib quad.mtl\n" + VERTICES
                + "usemtl textured\nf 1/1 3/1 4/1\nusemtl blue\nf 1/2 2/2 3/2\n");
    }

    /** A scene file's camera that sees the square fill a square picture: from 5 in front of it, 60° wide. */
    public static final String CAMERA = "camera: { position: [0, 0, -5], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 60 }\n";
}
