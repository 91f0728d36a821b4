package raytracer.scene.file;

import java.util.List;

import raytracer.mesh.TriangleMesh;
import raytracer.scene.Models;

/** {@code generate: bumpy-ball, rings, segments}: the benchmark's bumpy ball, two triangles per ring and segment. */
final class BumpyBallGenerator implements MeshGenerator {

    /** Ring × segment quads at most: 4 million triangles. */
    private static final long MAX_QUADS = 2_000_000;

    @Override
    public String name() {
        return "bumpy-ball";
    }

    @Override
    public List<String> keys() {
        return List.of("rings", "segments");
    }

    @Override
    public TriangleMesh generate(final Section m) {
        final int rings = m.bounded("rings", 100, 3, 4096), segments = m.bounded("segments", 100, 3, 4096);
        if ((long) rings * segments > MAX_QUADS)
            throw m.error("segments", rings + " rings of " + segments + " segments make " + 2L * rings * segments
                    + " triangles, more than the limit of " + 2 * MAX_QUADS);
        return Models.bumpyBall(rings, segments);
    }
}
