package raytracer.scene.file;

import java.util.List;

import raytracer.mesh.TriangleMesh;
import raytracer.scene.Models;

/** {@code generate: pebble}: the project's bunny-sized model, the one it ships as scenes/pebble.obj. */
final class PebbleGenerator implements MeshGenerator {

    @Override
    public String name() {
        return "pebble";
    }

    @Override
    public List<String> keys() {
        return List.of();
    }

    @Override
    public TriangleMesh generate(final Section m) {
        return Models.pebble();
    }
}
