package raytracer.shade;

import raytracer.core.Hit;
import raytracer.core.Trace;
import raytracer.image.TextureImage;
import raytracer.kernel.ShadingKernel;
import raytracer.math.Color;
import raytracer.math.Vec2;

/**
 * An image's colour at the hit's texture coordinates, times a tint (an MTL file's Kd, white
 * otherwise): bilinear, the image repeating in both directions, v = 0 at its bottom, as
 * {@link ShadingKernel#texture} computes it for the engine too. A mesh with {@code vt} coordinates
 * gives its own; other shapes give the course's (barycentric, spherical, planar). Takes no light:
 * wrap it in Phong for that.
 */
public final class Texture implements CompilableShader {

    private final TextureImage image;
    private final Color tint;

    public Texture(final TextureImage image, final Color tint) {
        if (image == null || tint == null)
            throw new IllegalArgumentException("a texture needs an image and a tint, got " + image + " and " + tint);
        this.image = image;
        this.tint = tint;
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        final Vec2 uv = hit.getUV();
        final float[] c = new float[3];
        ShadingKernel.texture(image.texels(), image.width(), image.height(), uv.x(), uv.y(), tint.x(), tint.y(),
                tint.z(), c);
        return new Color(c[0], c[1], c[2]);
    }

    @Override
    public <T> T describe(final Parts<T> parts) {
        return parts.texture(image, tint);
    }

    @Override
    public String toString() {
        return "Texture[" + image + ", tint " + tint + "]";
    }
}
