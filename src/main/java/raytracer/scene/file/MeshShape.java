package raytracer.scene.file;

import java.util.ArrayList;
import java.util.List;

import raytracer.geom.Primitive;

/**
 * {@code mesh: { file | generate, ... }}: a triangle mesh from an OBJ file or a generator, placed by
 * scale, rotate, fit and translate, shaded flat, smooth or with a crease angle ({@link SceneMeshes}).
 */
final class MeshShape implements ShapeKind {

    /** The mesh section's keys: its own and every generator's. */
    private static final String[] KEYS = keys().toArray(String[]::new);

    static List<String> keys() {
        final List<String> keys = new ArrayList<>(List.of("file", "generate", "scale", "up", "rotate", "fit", "translate",
                "model", "two-sided", "smooth"));
        keys.addAll(SceneKinds.generatorKeys());
        return keys;
    }

    @Override
    public String key() {
        return "mesh";
    }

    @Override
    public String example() {
        return "mesh: { generate: octahedron, levels: 2, translate: [0, 1, 0] }";
    }

    @Override
    public Primitive read(final Section o, final SceneMeshes meshes) {
        // Without a material of the scene's, a mesh takes its file's own (mtllib, usemtl).
        return meshes.mesh(o.section("mesh", KEYS), !o.has("material"));
    }
}
