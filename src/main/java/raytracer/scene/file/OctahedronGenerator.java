package raytracer.scene.file;

import java.util.List;

import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;

/** {@code generate: octahedron, levels}: a unit sphere made of an octahedron subdivided levels times. */
final class OctahedronGenerator implements MeshGenerator {

    @Override
    public String name() {
        return "octahedron";
    }

    @Override
    public List<String> keys() {
        return List.of("levels");
    }

    @Override
    public TriangleMesh generate(final Section m) {
        return SubdividedOctahedron.generate(m.bounded("levels", 4, 0, 8), d -> 1);
    }
}
