package raytracer.scene.file;

import java.io.FileNotFoundException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import raytracer.geom.Primitive;
import raytracer.math.Vec3;
import raytracer.mesh.MeshPrimitive;
import raytracer.mesh.ObjParser;
import raytracer.mesh.SubdividedOctahedron;
import raytracer.mesh.TriangleMesh;
import raytracer.mesh.TwoSided;
import raytracer.scene.CourseScene;
import raytracer.scene.MeshStats;
import raytracer.scene.ModelSource;
import raytracer.scene.Models;

/**
 * A scene file's meshes: read from OBJ files (relative to the scene; the one marked
 * {@code model: true} replaced by the command line's model, if it gives one) or generated, each a
 * {@link MeshPrimitive}, two-sided and shaded smooth or flat as the file (or the command line) says.
 */
final class SceneMeshes {

    /** A generated ball of at most this many quads (two triangles each): 4 million triangles. */
    private static final long MAX_BALL_QUADS = 2_000_000;

    private final Path dir;
    private final Path modelOverride;
    private final Boolean smoothOverride;
    private final List<MeshStats> stats = new ArrayList<>();
    private int triangles;
    private boolean modelReplaced;

    /**
     * @param dir            where the scene file is: mesh files are found relative to it
     * @param modelOverride  the file that replaces the mesh marked model: true, or null
     * @param smoothOverride smooth (true) or flat (false) shading for every mesh, or null: as each says
     */
    SceneMeshes(final Path dir, final Path modelOverride, final Boolean smoothOverride) {
        this.dir = dir;
        this.modelOverride = modelOverride;
        this.smoothOverride = smoothOverride;
    }

    Primitive mesh(final Section m) {
        final float scale = m.number("scale", 1);
        final Vec3 translate = m.has("translate") ? m.vector("translate") : Vec3.ZERO;
        final boolean model = m.flag("model", false);
        final boolean twoSided = m.flag("two-sided", true);
        final Boolean fileSmooth = m.has("smooth") ? m.flag("smooth", false) : null;
        // --smooth and --no-smooth speak for every mesh, whatever the file says.
        final Boolean smooth = smoothOverride != null ? smoothOverride : fileSmooth;
        final TriangleMesh mesh;
        if (m.has("file") && m.has("generate"))
            throw m.error("generate", "a mesh is read from a file or generated, not both");
        if (model && modelOverride != null)
            modelReplaced = true;
        if (m.has("file") || (model && modelOverride != null)) {
            final Path file = model && modelOverride != null ? modelOverride : dir.resolve(m.string("file"));
            // The override replaces whatever the scene names as its model.
            m.skip("file", "generate", "levels", "rings", "segments");
            if (Files.isDirectory(file))
                throw m.error("file", "the model file " + file + " is a directory, not a file");
            final ObjParser.Result read;
            try {
                read = ModelSource.file(file.toString()).mesh(scale, translate);
            } catch (final FileNotFoundException e) {
                throw m.error("file", "the model file " + file + (Files.exists(file) ? " cannot be read: " + e.getMessage()
                        : " does not exist"));
            } catch (final UncheckedIOException e) {
                throw m.error("file", "the model file " + file + " " + e.getCause().getMessage());
            }
            mesh = read.mesh();
            stats.add(new MeshStats(file.toString(), mesh.vertexCount(), read.faces(), mesh.triangleCount(),
                    read.degenerateFaces()));
        } else {
            final String generator = m.string("generate");
            final TriangleMesh generated;
            switch (generator) {
                case "bumpy-ball":
                    final int rings = m.bounded("rings", 100, 3, 4096), segments = m.bounded("segments", 100, 3, 4096);
                    if ((long) rings * segments > MAX_BALL_QUADS)
                        throw m.error("segments", rings + " rings of " + segments + " segments make "
                                + 2L * rings * segments + " triangles, more than the limit of " + 2 * MAX_BALL_QUADS);
                    generated = Models.bumpyBall(rings, segments);
                    break;
                case "pebble":
                    generated = Models.pebble();
                    break;
                case "octahedron":
                    generated = SubdividedOctahedron.generate(m.bounded("levels", 4, 0, 8), d -> 1);
                    break;
                default:
                    throw m.error("generate", "should be bumpy-ball, pebble or octahedron, found '" + generator + "'");
            }
            mesh = generated.transformed(scale, translate.x(), translate.y(), translate.z());
            stats.add(new MeshStats("generated " + generator, mesh.vertexCount(), mesh.triangleCount(),
                    mesh.triangleCount(), 0));
        }
        m.done();
        triangles += mesh.triangleCount();
        final MeshPrimitive primitive = new MeshPrimitive(CourseScene.shaded(mesh, smooth));
        return twoSided ? new TwoSided(primitive) : primitive;
    }

    /** What each mesh read so far is made of. */
    List<MeshStats> stats() {
        return List.copyOf(stats);
    }

    /** The triangles of the meshes read so far. */
    int triangles() {
        return triangles;
    }

    /** Whether the command line's model replaced a mesh marked model: true. */
    boolean modelReplaced() {
        return modelReplaced;
    }
}
