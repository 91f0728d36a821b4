package raytracer.shade;

import raytracer.core.Shader;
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
    }
}
