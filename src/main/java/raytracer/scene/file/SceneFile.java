package raytracer.scene.file;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import raytracer.core.Camera;
import raytracer.core.LightSource;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.def.Accelerator;
import raytracer.core.def.BVH;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;
import raytracer.pixels.Sampling;
import raytracer.pixels.StopRule;
import raytracer.provenance.Own;
import raytracer.render.RenderLimits;
import raytracer.sampling.SamplePattern;
import raytracer.scene.CourseScene;
import raytracer.scene.MeshStats;

/**
 * Scenes described in YAML files: image, camera, point lights, named materials and objects, built
 * with the course's classes. Paths resolve relative to the scene file. Every mistake (YAML syntax,
 * an unknown key, a wrong type, a missing field or model, a value the course's factories reject)
 * is a {@link SceneFileException} naming the file, the line and the key. The format is described in
 * docs/scenes.md; the kinds of material, shape and generated mesh are {@link SceneKinds}.
 */
public final class SceneFile {

    /** A loaded scene and how it wants to be rendered. */
    public record Loaded(Scene scene, int width, int height, int superSample, Sampling sampling, int objects,
            int triangles, boolean modelReplaced, List<MeshStats> meshes) {
    }

    private final String name;
    private final SceneMaterials materials;
    private final SceneMeshes meshes;
    private int objects;

    private final Image image;

    /**
     * What the command line says of the image, in place of the file's where not null, the bytes a
     * pixel of the output format takes ({@link RenderLimits}), and whether every mesh is shaded
     * smooth or flat (null: as each mesh says).
     */
    public record Image(Integer width, Integer height, Integer superSample, int bytesPerPixel, Boolean smooth) {
        /** The file's image, as a PNG, its meshes shaded as the file says. */
        public static final Image AS_WRITTEN = new Image(null, null, null, RenderLimits.PNG_BYTES, null);
    }

    private SceneFile(final Path file, final Path modelOverride, final Image image) {
        this.name = file.toString();
        this.image = image;
        this.materials = new SceneMaterials(name, file.toAbsolutePath().getParent());
        this.meshes = new SceneMeshes(file.toAbsolutePath().getParent(), modelOverride, image.smooth());
    }

    /**
     * Loads the scene file; a non-null modelOverride replaces the file of the mesh marked
     * {@code model: true}.
     */
    public static Loaded load(final Path file, final Path modelOverride) {
        return load(file, modelOverride, Image.AS_WRITTEN);
    }

    /**
     * Loads the scene file for the image the command line asks for: where it gives another size
     * than the file's, the camera follows the new aspect ratio, keeping its vertical field of view
     * ({@code fov}) or, for the course's {@code distance}/{@code width}/{@code height} cameras, its
     * width, as the built-in course scene does. The image must stay within {@link RenderLimits}.
     */
    public static Loaded load(final Path file, final Path modelOverride, final Image image) {
        final YamlNode root;
        try (InputStream in = new BufferedInputStream(Files.newInputStream(file))) {
            root = YamlNode.read(in, file.toString());
        } catch (final NoSuchFileException e) {
            throw new SceneFileException(file.toString(), 1, "", "no such scene file", e);
        } catch (final IOException e) {
            throw new SceneFileException(file.toString(), 1, "", "cannot be read: " + e.getMessage(), e);
        }
        return new SceneFile(file, modelOverride, image).build(root);
    }

    private Loaded build(final YamlNode rootNode) {
        final Section root = new Section(name, "", rootNode, "image", "camera", "lights", "materials", "objects",
                "accelerator");
        // Without an image section (or a key of it), the course's image: 640 × 480 at supersample 2.
        final Section section = root.has("image") ? root.section("image", "width", "height", "supersample", "sampler", "seed",
                "max-error", "min-samples", "background")
                : Section.empty(name, "image");
        final int fileWidth = section.bounded("width", CourseScene.WIDTH, 1, RenderLimits.MAX_SIDE);
        final int fileHeight = section.bounded("height", CourseScene.HEIGHT, 1, RenderLimits.MAX_SIDE);
        final int width = image.width() != null ? image.width() : fileWidth;
        final int height = image.height() != null ? image.height() : fileHeight;
        final int fileSuperSample = section.bounded("supersample", CourseScene.SUPERSAMPLE, 1, RenderLimits.MAX_SUPERSAMPLE);
        final int superSample = image.superSample() != null ? image.superSample() : fileSuperSample;
        final String tooBig = RenderLimits.image(width, height, superSample, image.bytesPerPixel());
        if (tooBig != null)
            throw root.error("image", tooBig);
        final SamplePattern sampler = sampler(section);
        final long seed = section.bounded("seed", (int) Sampling.DEFAULT_SEED, 0, RenderLimits.MAX_SEED);
        final Float maxError = section.has("max-error") ? section.number("max-error") : null;
        if (maxError != null && !(maxError >= 0 && maxError <= 255))
            throw section.error("max-error", "should be between 0 and 255 levels, found " + maxError);
        final int mostSamples = RenderLimits.MAX_SUPERSAMPLE * RenderLimits.MAX_SUPERSAMPLE;
        final Integer minSamples = section.has("min-samples") ? section.bounded("min-samples", 0, 2, mostSamples) : null;
        if (minSamples != null && maxError == null)
            throw section.error("min-samples", "only counts with max-error");
        final Color background = section.has("background") ? section.color("background") : Color.BLACK;
        section.done();
        final Camera camera = camera(root.section("camera", "position", "lookAt", "up", "distance", "width", "height",
                "fov"), width, height, width * fileHeight != height * fileWidth);
        final List<LightSource> lights = new ArrayList<>();
        if (root.has("lights"))
            for (final YamlNode l : root.list("lights")) {
                final Section light = new Section(name, "lights", l, "position", "color");
                lights.add(new PointLightSource(light.point("position"),
                        light.has("color") ? light.color("color") : Color.WHITE));
                light.done();
            }
        if (root.has("materials")) {
            final Section m = new Section(name, "materials", root.get("materials"));
            materials.declare(m.node.map);
        }
        final Accelerator accel = accelerator(root, "accelerator");
        for (final YamlNode o : root.list("objects"))
            add(accel, o, "objects");
        if (accel instanceof BVH)
            ((BVH) accel).buildBVH();
        root.done();
        final StopRule stop = maxError == null ? StopRule.ALL : StopRule.ErrorBelow.of(maxError, minSamples);
        return new Loaded(new FileScene(camera, lights, accel, background), width, height, superSample,
                new Sampling(sampler, seed, stop), objects, meshes.triangles(), meshes.modelReplaced(), meshes.stats());
    }

    private static SamplePattern sampler(final Section image) {
        if (!image.has("sampler"))
            return SamplePattern.COURSE;
        final String id = image.string("sampler");
        try {
            return SamplePattern.byId(id);
        } catch (final IllegalArgumentException e) {
            throw image.error("sampler", "should be " + SamplePattern.names() + ", found '" + id + "'");
        }
    }

    /** The camera for an image of width × height; reshaped: of another aspect ratio than the file's. */
    private Camera camera(final Section c, final int width, final int height, final boolean reshaped) {
        final Point position = c.point("position"), lookAt = c.point("lookAt");
        final Vec3 up = c.has("up") ? c.vector("up") : Vec3.Y;
        final Vec3 gaze = lookAt.sub(position);
        if (!(gaze.sdot() > 0))
            throw c.error("lookAt", "is the camera's position: the camera looks nowhere");
        if (!(up.cross(gaze).sdot() > 0))
            throw c.error("up", "is parallel to the view (or zero): it says nothing about which way is up");
        if (c.has("fov")) {
            final float fov = c.number("fov");
            if (!(fov > 0 && fov < 180))
                throw c.error("fov", "should be an angle between 0 and 180 degrees, found " + fov);
            final float h = (float) (2 * Math.tan(Math.toRadians(fov) / 2));
            c.done();
            return new PerspectiveCamera(position, lookAt, up, 1, h * width / height, h);
        }
        final float distance = c.number("distance"), w = c.number("width"), h = c.number("height");
        c.done();
        // As the built-in course scene's camera: the width kept, the height following the image.
        return new PerspectiveCamera(position, lookAt, up, distance, w, reshaped ? w * height / width : h);
    }

    private Accelerator accelerator(final Section s, final String key) {
        final String kind = s.has(key) ? s.string(key) : "list";
        switch (kind) {
            case "list":
                return new SimpleAccelerator();
            case "bvh":
                return new BVH();
            default:
                throw s.error(key, "should be 'list' or 'bvh', found '" + kind + "'");
        }
    }

    private void add(final Accelerator to, final YamlNode node, final String path) {
        final List<String> entries = new ArrayList<>(SceneKinds.shapeKeys());
        entries.add("group");
        final List<String> keys = new ArrayList<>(entries);
        keys.add("material");
        final Section o = new Section(name, path, node, keys.toArray(String[]::new));
        final List<String> found = entries.stream().filter(o::has).toList();
        if (found.size() != 1)
            throw o.error(o.node, "", "an object needs exactly one of " + String.join(", ", entries) + "; found "
                    + (found.isEmpty() ? "none" : String.join(", ", found)), null);
        if (found.get(0).equals("group")) {
            final Section g = o.section("group", "accelerator", "objects");
            final Accelerator inner = accelerator(g, "accelerator");
            for (final YamlNode child : g.list("objects"))
                add(inner, child, g.path + ".objects");
            if (inner instanceof BVH)
                ((BVH) inner).buildBVH();
            g.done();
            o.done();
            to.add(inner);
            return;
        }
        final ShapeKind kind = SceneKinds.SHAPES.stream().filter(k -> k.key().equals(found.get(0))).findFirst()
                .orElseThrow();
        final Primitive primitive;
        try {
            primitive = kind.read(o, meshes);
        } catch (final IllegalArgumentException e) {
            if (e instanceof SceneFileException)
                throw e;
            throw o.error(o.get(kind.key()), kind.key(), e.getMessage(), e);
        }
        final Shader own = meshes.ownMaterials(primitive);
        final Shader shader = own != null ? own : materials.material(o, "material");
        o.done();
        to.add(new StandardObj(primitive, shader));
        objects++;
    }

    /** The course's scene with the background the file asks for; traced and compiled like any. */
    static final class FileScene extends StandardScene implements Own {
        private final Color background;

        FileScene(final Camera camera, final List<LightSource> lights, final Primitive accel, final Color background) {
            super(camera, lights, accel);
            this.background = background;
        }

        @Override
        public Color getBackground() {
            return background;
        }
    }
}
