package raytracer.scene.file;

import java.io.FileNotFoundException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

import raytracer.core.Shader;
import raytracer.course.MainScene;
import raytracer.geom.Primitive;
import raytracer.math.Vec3;
import raytracer.mesh.Orientation;
import raytracer.mesh.TriangleMesh;
import raytracer.obj.ObjParser;
import raytracer.primitive.MeshPrimitive;
import raytracer.primitive.TwoSided;
import raytracer.scene.CourseScene;
import raytracer.scene.MeshStats;
import raytracer.scene.ModelMaterials;
import raytracer.scene.ModelSource;

/**
 * A scene file's meshes: read from OBJ files (relative to the scene; the one marked
 * {@code model: true} replaced by the command line's model, if it gives one) or generated, each a
 * {@link MeshPrimitive}, two-sided and shaded smooth or flat as the file (or the command line) says,
 * with its OBJ file's own materials where the scene gives it none.
 */
final class SceneMeshes {

    private final Path dir;
    private final Path modelOverride;
    private final Boolean smoothOverride;
    private final List<MeshStats> stats = new ArrayList<>();
    private final Map<Primitive, Shader> own = new IdentityHashMap<>();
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

    /**
     * The mesh the section describes; with ownMaterials, its file's materials are read too
     * ({@link #ownMaterials}).
     */
    Primitive mesh(final Section m, final boolean ownMaterials) {
        // scale: a number, or one per axis; up: the axis turned to +y; rotate: degrees about x, then y,
        // then z; fit: the largest side.
        final float[] scale = m.has("scale") && m.get("scale").kind == YamlNode.Kind.LIST ? m.triple(m.get("scale"), "scale")
                : new float[] { m.number("scale", 1), Float.NaN, Float.NaN };
        final Vec3 rotate = m.has("rotate") ? m.vector("rotate") : Vec3.ZERO;
        final double[] rotation = Orientation.rotation(rotate.x(), rotate.y(), rotate.z());
        final double[] turn = m.has("up") ? Orientation.times(rotation, up(m)) : rotation;
        final float fit = m.has("fit") ? m.number("fit") : Float.NaN;
        if (m.has("fit") && !(fit > 0))
            throw m.error("fit", "should be the size of the mesh's largest side, above 0, found " + fit);
        final boolean placed = !Float.isNaN(scale[1]) || !rotate.equals(Vec3.ZERO) || m.has("up") || m.has("fit");
        final Vec3 translate = m.has("translate") ? m.vector("translate") : Vec3.ZERO;
        final boolean model = m.flag("model", false);
        final boolean twoSided = m.flag("two-sided", true);
        // smooth: true, false, or a crease angle in degrees.
        final boolean creased = m.has("smooth") && m.get("smooth").number;
        final float crease = creased ? m.number("smooth") : 180;
        if (creased && !(crease > 0 && crease <= 180))
            throw m.error("smooth", "should be true, false or a crease angle above 0 and at most 180 degrees, found "
                    + crease);
        final Boolean fileSmooth = creased ? Boolean.TRUE : m.has("smooth") ? m.flag("smooth", false) : null;
        // --smooth and --no-smooth speak for every mesh, whatever the file says.
        final Boolean smooth = smoothOverride != null ? smoothOverride : fileSmooth;
        final TriangleMesh mesh;
        ModelMaterials materials = null;
        if (m.has("file") && m.has("generate"))
            throw m.error("generate", "a mesh is read from a file or generated, not both");
        if (model && modelOverride != null)
            modelReplaced = true;
        if (m.has("file") || (model && modelOverride != null)) {
            final Path file = model && modelOverride != null ? modelOverride : dir.resolve(m.string("file"));
            // Messages name the file without the ../ of its way there; it is read as it was given.
            final String shown = file.normalize().toString();
            // The override replaces whatever the scene names as its model; elsewhere a generator's key
            // beside a file is a mistake that done() names.
            if (model && modelOverride != null) {
                m.skip("file", "generate");
                m.skip(SceneKinds.generatorKeys().toArray(String[]::new));
            }
            if (Files.isDirectory(file))
                throw m.error("file", "the model file " + shown + " is a directory, not a file");
            final ObjParser.Result read;
            final ModelSource source = ModelSource.file(file.toString());
            try {
                read = source.mesh(placed ? 1 : scale[0], placed ? Vec3.ZERO : translate);
            } catch (final FileNotFoundException e) {
                throw m.error("file", "the model file " + shown + (Files.exists(file) ? " cannot be read: " + e.getMessage()
                        : " does not exist"));
            } catch (final UncheckedIOException e) {
                throw m.error("file", "the model file " + shown + " " + e.getCause().getMessage());
            }
            mesh = placed ? place(read.mesh(), scale, turn, fit, translate, m) : read.mesh();
            materials = ownMaterials && read.materials().any()
                    ? source.materials(read.materials(), MainScene.modelShader()) : null;
            stats.add(MeshStats.of(shown, read, materials));
        } else {
            final String generator = m.string("generate");
            final TriangleMesh generated = SceneKinds.GENERATORS.stream().filter(g -> g.name().equals(generator))
                    .findFirst().orElseThrow(() -> m.error("generate", "should be " + SceneKinds.generatorNames()
                            + ", found '" + generator + "'" + Nearest.suggestion(generator,
                                    SceneKinds.GENERATORS.stream().map(MeshGenerator::name).toList())))
                    .generate(m);
            mesh = placed ? place(generated, scale, turn, fit, translate, m)
                    : generated.transformed(scale[0], translate.x(), translate.y(), translate.z());
            stats.add(new MeshStats("generated " + generator, mesh.vertexCount(), mesh.triangleCount(),
                    mesh.triangleCount(), 0));
        }
        m.done();
        triangles += mesh.triangleCount();
        final TriangleMesh shaded = creased && !Boolean.FALSE.equals(smoothOverride) ? mesh.smooth(crease)
                : CourseScene.shaded(mesh, smooth);
        final MeshPrimitive primitive = new MeshPrimitive(shaded);
        final Primitive made = twoSided ? new TwoSided(primitive) : primitive;
        if (materials != null)
            own.put(made, materials.shader());
        return made;
    }

    /**
     * The materials of the mesh primitive's own file (its MTL libraries'), where it was read with
     * them and its file names any; null otherwise.
     */
    Shader ownMaterials(final Primitive mesh) {
        return own.get(mesh);
    }

    /** The rotation that makes the axis the up key names +y. */
    private static double[] up(final Section m) {
        final String axis = m.string("up");
        try {
            return Orientation.up(axis);
        } catch (final IllegalArgumentException e) {
            throw m.error("up", "should be " + Orientation.AXIS_NAMES + ", found '" + axis + "'");
        }
    }

    /**
     * The mesh scaled (per axis), turned (its up axis to +y, then rotated about x, then y, then z: the
     * matrix r) and moved; with fit, then scaled uniformly to that largest side and moved so that the
     * bottom centre of its box is at translate.
     */
    private static TriangleMesh place(final TriangleMesh mesh, final float[] scale, final double[] r, final float fit,
            final Vec3 translate, final Section m) {
        final double sx = scale[0], sy = Float.isNaN(scale[1]) ? scale[0] : scale[1],
                sz = Float.isNaN(scale[2]) ? scale[0] : scale[2];
        final double[] matrix = { r[0] * sx, r[1] * sy, r[2] * sz, r[3] * sx, r[4] * sy, r[5] * sz, r[6] * sx, r[7] * sy,
                r[8] * sz };
        final TriangleMesh turned;
        try {
            turned = mesh.transformed(matrix, Float.isNaN(fit) ? translate.x() : 0, Float.isNaN(fit) ? translate.y() : 0,
                    Float.isNaN(fit) ? translate.z() : 0);
        } catch (final IllegalArgumentException e) {
            throw m.error("scale", "flattens the mesh: a scale of 0 on an axis");
        }
        if (Float.isNaN(fit))
            return turned;
        final float[] b = turned.bounds();
        final float side = Math.max(b[3] - b[0], Math.max(b[4] - b[1], b[5] - b[2]));
        final float s = side > 0 ? fit / side : 1;
        return turned.transformed(s, translate.x() - s * (b[0] + b[3]) / 2, translate.y() - s * b[1],
                translate.z() - s * (b[2] + b[5]) / 2);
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
