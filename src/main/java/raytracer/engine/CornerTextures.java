package raytracer.engine;

/**
 * A textured source's texture coordinates: (u, v) k at {@code textures[2k]}, corner c of part p
 * using {@code corners[3p + c]}; a part with a corner of −1 has the barycentric coordinates. Read only.
 */
public final class CornerTextures {

    final float[] textures;
    final int[] corners;

    public CornerTextures(final float[] textures, final int[] corners) {
        if (textures.length % 2 != 0 || corners.length % 3 != 0)
            throw new IllegalArgumentException("texture coordinates come in pairs and corners in triples, got "
                    + textures.length + " and " + corners.length);
        this.textures = textures;
        this.corners = corners;
    }

    boolean textured(final int part) {
        return corners[3 * part] >= 0 && corners[3 * part + 1] >= 0 && corners[3 * part + 2] >= 0;
    }
}
