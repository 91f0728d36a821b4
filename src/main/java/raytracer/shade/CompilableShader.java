package raytracer.shade;

import java.util.List;

import raytracer.core.Shader;
import raytracer.image.TextureImage;
import raytracer.math.Color;
import raytracer.provenance.Own;

/**
 * A shader that says what it is made of, so that a renderer can evaluate it from tables instead of
 * calling {@link #shade}. A renderer trusts the description only of a class that declares this
 * interface itself ({@link Own}): a subclass, which may shade otherwise, is shaded through its own code.
 */
public interface CompilableShader extends Shader, Own {

    /** Tells parts what this shader is; returns what parts returned. */
    <T> T describe(Parts<T> parts);

    /** The kinds of shader there are, each with its parameters as the course's factories take them. */
    interface Parts<T> {
        T color(Color color);

        T checkerBoard(Shader a, Shader b, float scale);

        T phong(Shader inner, Color ambient, float diffuse, float specular, float shininess);

        /** An image's colour at the hit's texture coordinates, times the tint ({@link Texture}). */
        T texture(TextureImage image, Color tint);

        /**
         * One shader per triangle of a mesh: triangle t (its number in the mesh) shaded by
         * shaders.get(ofTriangle[t]) (see {@code raytracer.primitive.FaceMaterials}).
         */
        T byTriangle(List<Shader> shaders, int[] ofTriangle);
    }
}
