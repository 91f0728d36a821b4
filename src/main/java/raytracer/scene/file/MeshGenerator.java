package raytracer.scene.file;

import java.util.List;

import raytracer.mesh.TriangleMesh;

/**
 * A generated mesh a scene file can ask for ({@code mesh: { generate: NAME, ... }}): its name, its
 * own keys, and how it is made. Each is a file of its own and a line of {@link SceneKinds};
 * SceneKindsTest renders every one and fails while docs/scenes.md does not name it in backticks.
 */
interface MeshGenerator {

    /** The value of {@code generate} that asks for it. */
    String name();

    /** The keys of the mesh section that it reads. */
    List<String> keys();

    /** The mesh, as the mesh section m describes it, before it is placed. */
    TriangleMesh generate(Section m);
}
