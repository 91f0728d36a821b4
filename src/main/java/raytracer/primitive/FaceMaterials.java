package raytracer.primitive;

import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Shader;
import raytracer.core.Trace;
import raytracer.geom.TriangleHit;
import raytracer.math.Color;
import raytracer.shade.CompilableShader;

/**
 * A mesh's materials, face by face: triangle t of the mesh (its number there, in the mesh's order)
 * is shaded by {@code shaders.get(ofTriangle[t])}, as an OBJ file's {@code usemtl} groups ask. Put
 * it in the {@code StandardObj} of the mesh's {@link MeshPrimitive} (two-sided or not); the engine
 * shades it from a table of the same choice.
 */
public final class FaceMaterials implements CompilableShader {

    private final List<Shader> shaders;
    private final int[] ofTriangle;

    /** @param ofTriangle each triangle's shader, an index into shaders; not copied, so it must not change */
    public FaceMaterials(final List<Shader> shaders, final int[] ofTriangle) {
        for (final int s : ofTriangle)
            if (s < 0 || s >= shaders.size())
                throw new IllegalArgumentException("shader " + s + " is not one of the " + shaders.size() + " given");
        this.shaders = List.copyOf(shaders);
        this.ofTriangle = ofTriangle;
    }

    /** The shader of triangle t. */
    public Shader of(final int t) {
        return shaders.get(ofTriangle[t]);
    }

    @Override
    public Color shade(final Hit hit, final Trace trace) {
        final Hit h = TwoSided.unwrapped(hit);
        if (!(h instanceof TriangleHit) || ((TriangleHit) h).part() < 0 || ((TriangleHit) h).part() >= ofTriangle.length)
            throw new IllegalStateException("face materials shade the hits of their own mesh, not " + hit);
        return of(((TriangleHit) h).part()).shade(hit, trace);
    }

    @Override
    public <T> T describe(final Parts<T> parts) {
        return parts.byTriangle(shaders, ofTriangle);
    }

    @Override
    public String toString() {
        return "FaceMaterials" + shaders;
    }
}
