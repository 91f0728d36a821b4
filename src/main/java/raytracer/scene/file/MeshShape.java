package raytracer.scene.file;

import raytracer.geom.Primitive;

/**
 * {@code mesh: { file | generate, ... }}: a triangle mesh from an OBJ file or a generator, placed by
 * scale, rotate, fit and translate, shaded flat, smooth or with a crease angle ({@link SceneMeshes}).
 */
final class MeshShape implements ShapeKind {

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
        return meshes.mesh(o.section("mesh", "file", "generate", "levels", "rings", "segments", "scale", "rotate", "fit",
                "translate", "model", "two-sided", "smooth"));
    }
}
