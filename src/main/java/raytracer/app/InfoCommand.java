package raytracer.app;

import java.io.FileNotFoundException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.math.BigDecimal;
import java.math.MathContext;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

import raytracer.compile.CompiledScene;
import raytracer.course.MainScene;
import raytracer.core.Scene;
import raytracer.engine.EngineScene;
import raytracer.engine.Shapes;
import raytracer.math.Vec3;
import raytracer.mesh.Orientation;
import raytracer.mesh.TriangleMesh;
import raytracer.obj.ObjParser;
import raytracer.scene.CourseScene;
import raytracer.scene.MeshStats;
import raytracer.scene.ModelMaterials;
import raytracer.scene.ModelSource;
import raytracer.scene.file.SceneFile;

/** {@code info [SCENE]}: what a scene holds and what its compiled form costs. */
@Command(name = "info", mixinStandardHelpOptions = true, versionProvider = Cli.Version.class,
        description = "Prints object and triangle counts, bounds, BVH statistics and memory of SCENE.")
final class InfoCommand implements Callable<Integer> {

    @Parameters(arity = "0..1", paramLabel = "SCENE", description = "a YAML scene file (default: the course's scene)")
    Path sceneFile;
    @Option(names = "--model", paramLabel = "FILE", description = "OBJ model in the bunny's place")
    Path model;

    private final PrintStream out, err;

    InfoCommand(final PrintStream out, final PrintStream err) {
        this.out = out;
        this.err = err;
    }

    @Override
    public Integer call() throws UsageException {
        final boolean obj = sceneFile != null
                && sceneFile.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".obj");
        RenderCommand.readable(sceneFile, obj ? "model" : "scene");
        RenderCommand.readable(model, "model");
        if (obj)
            return describeModel(sceneFile);
        // info describes; the warnings are render's, where they change what is rendered.
        final SceneLoading.Loaded loaded = SceneLoading.load(sceneFile, model, false, null, SceneFile.Image.AS_WRITTEN,
                CourseScene.ModelForm.MESH, new PrintStream(OutputStream.nullOutputStream()));
        final Scene scene = loaded.scene();
        final List<MeshStats> meshes = loaded.meshes();
        final long t0 = System.nanoTime();
        final CompiledScene compiled = CompiledScene.of(scene);
        final long t1 = System.nanoTime();
        out.println("scene: " + (sceneFile == null ? "the course's" : sceneFile));
        out.println("lights: " + scene.getLightSources().size());
        for (final MeshStats m : meshes)
            out.println("mesh " + m.describe());
        if (compiled == null) {
            out.println("not compiled (it holds the class path's own " + String.join(", ", CompiledScene.uncompiled(scene))
                    + "): searched and shaded by its own objects, as the course's renderer does");
            return RenderCommand.OK;
        }
        final Shapes g = compiled.shapes();
        out.println("shapes: " + MeshStats.count(g.triangleCount(), "triangle", "triangles") + ", "
                + MeshStats.count(g.sphereCount(), "sphere", "spheres") + ", "
                + MeshStats.count(g.planeCount(), "plane", "planes"));
        final float[] b = g.bounds();
        out.println(g.nodeCount() == 0 ? "bounds: no finite shapes"
                : String.format(Locale.ROOT, "bounds of the finite shapes: (%s, %s, %s) .. (%s, %s, %s)", b[0], b[1], b[2],
                        b[3], b[4], b[5]));
        if (g.unbounded())
            out.println("unbounded: " + MeshStats.count(g.planeCount(), "plane", "planes"));
        out.printf(Locale.ROOT, "BVH: %d nodes, depth %d (the scene compiled in %.1f ms)%n", g.nodeCount(), g.depth(),
                (t1 - t0) / 1e6);
        out.printf(Locale.ROOT, "compiled form: %.1f MB%s%n", g.bytes() / 1e6, g.triangleCount() == 0 ? ""
                : String.format(Locale.ROOT, " (%.1f bytes per triangle)", (double) g.bytes() / g.triangleCount()));
        final List<EngineScene.BinsSize> bins = compiled.engine().bins();
        if (bins.isEmpty())
            out.println("bins: none (camera and shadow rays search the BVH)");
        for (final EngineScene.BinsSize s : bins)
            out.printf(Locale.ROOT, "bins around %s: %,d cells, %,d entries (shape and cell), %.1f MB%n", s.around(), s.cells(),
                    s.entries(), s.bytes() / 1e6);
        return RenderCommand.OK;
    }

    /** An OBJ model: what it holds, how large it is, and where the course scene would put it. */
    private int describeModel(final Path file) throws UsageException {
        final ObjParser.Result read;
        final ModelSource source = ModelSource.file(file.toString());
        try {
            read = source.mesh(1, Vec3.ZERO);
        } catch (final FileNotFoundException e) {
            throw new UsageException("cannot read the model: " + e.getMessage());
        }
        final TriangleMesh mesh = read.mesh();
        final ModelMaterials materials = source.materials(read.materials(), MainScene.modelShader());
        final MeshStats stats = MeshStats.of(file.toString(), read, materials);
        for (final String w : stats.warnings())
            err.println("raytracer: warning: " + w);
        out.println("model " + stats.describe());
        if (!stats.ignored().isEmpty())
            out.println("ignored: " + stats.ignored());
        out.println("normals: " + (mesh.hasNormals() ? "from the file (vn), shaded smooth" : "none, shaded flat"));
        final int textured = mesh.texturedTriangles();
        out.println("texture coordinates: " + (textured == 0 ? "none"
                : String.format(Locale.ROOT, "%,d (vt), on %s", mesh.textureCoordinates().length / 2,
                        textured == mesh.triangleCount() ? "every triangle"
                                : MeshStats.count(textured, "triangle", "triangles") + " of " + mesh.triangleCount())));
        if (!read.materials().any())
            out.println("materials: none (the model renders in the course's green, or a scene file's material)");
        for (final String line : materials.description())
            out.println(line);
        final float[] b = mesh.bounds();
        out.printf(Locale.ROOT, "bounds: (%s, %s, %s) .. (%s, %s, %s), size %s × %s × %s%n", shown(b[0]), shown(b[1]),
                shown(b[2]), shown(b[3]), shown(b[4]), shown(b[5]), shown(b[3] - b[0]), shown(b[4] - b[1]),
                shown(b[5] - b[2]));
        final Orientation.Guess up = Orientation.guessUp(mesh);
        out.println("up: " + up.axis() + ", probably (a guess: " + up.reason() + ")" + (up.axis().equals("y") ? ""
                : "; stand it upright with --up " + up.axis()));
        out.println("as --model it is scaled by 25 and moved by (-3, 0, 0), as the course's bunny is; render it with "
                + "--model " + file + " (and --fit to give it the bunny's place and size, whatever its units)");
        return RenderCommand.OK;
    }

    /** Six significant digits, without trailing zeros: a coordinate as a person reads it. */
    private static String shown(final float x) {
        return Float.isFinite(x) ? new BigDecimal(x).round(new MathContext(6)).stripTrailingZeros().toPlainString()
                : Float.toString(x);
    }
}
