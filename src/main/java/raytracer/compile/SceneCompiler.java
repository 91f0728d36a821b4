package raytracer.compile;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.function.Consumer;

import raytracer.core.Camera;
import raytracer.core.LightSource;
import raytracer.core.Obj;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Scene;
import raytracer.core.def.BVH;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.engine.CornerNormals;
import raytracer.engine.CornerTextures;
import raytracer.engine.EngineScene;
import raytracer.engine.PartOrder;
import raytracer.engine.PinholeCamera;
import raytracer.engine.Shapes;
import raytracer.engine.ShapesBuilder;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.mesh.TriangleMesh;
import raytracer.primitive.CourseBvhOrder;
import raytracer.primitive.MeshPrimitive;
import raytracer.primitive.TwoSided;
import raytracer.provenance.Own;

/**
 * Translates a course scene into the engine's description. It translates only objects of the
 * project's own classes ({@link Own}: not a user's class of the same name, nor a subclass): their
 * containers (SimpleAccelerator, BVH) are opened and their objects visited in the order their own
 * search tries them, which numbers the engine's sources so that ties go the same way (see
 * {@link Shapes}); a {@link StandardObj} with a {@link FlatPrimitive} becomes shapes and a material.
 * A scene that holds any other object (a user's BVH, a Plane of their own, a null) is not compiled
 * at all: it is searched by its own objects, as the course's renderer searches it, so that those
 * objects are asked exactly what the course would ask them, in its order. Point lights, the
 * perspective camera and the background become numbers; a shader of a user's class stays foreign
 * and shades through its own code.
 */
final class SceneCompiler {

    private final ShapesBuilder shapes = new ShapesBuilder();
    private final ShapeSink sink = new ShapeSink(shapes);
    private final MaterialCompiler materials;
    private final List<Obj> sourceObj = new ArrayList<>();
    private final List<FlatPrimitive> sourcePrimitive = new ArrayList<>();
    private final List<CornerNormals> sourceNormals = new ArrayList<>();
    private final List<CornerTextures> sourceTextures = new ArrayList<>();
    private int[] sourceMaterial = new int[16];
    private boolean[] sourceTwoSided = new boolean[16];

    private SceneCompiler(final boolean lightsKnown) {
        this.materials = new MaterialCompiler(lightsKnown);
    }

    /**
     * The scene compiled, or null for a scene that is not all the project's own (see
     * {@link #foreignClasses}). The scene must not change afterwards.
     */
    static CompiledScene compile(final Scene scene) {
        if (!foreignClasses(scene).isEmpty())
            return null;
        boolean lightsKnown = true;
        final float[] lights = new float[6 * scene.getLightSources().size()];
        int l = 0;
        for (final LightSource light : scene.getLightSources()) {
            lightsKnown &= Own.is(light) && light.getClass() == PointLightSource.class;
            final Point p = light.getLocation();
            final Color c = light.getColor();
            lights[l++] = p.x();
            lights[l++] = p.y();
            lights[l++] = p.z();
            lights[l++] = c.x();
            lights[l++] = c.y();
            lights[l++] = c.z();
        }
        final SceneCompiler c = new SceneCompiler(lightsKnown);
        c.collect(((StandardScene) scene).getAccelerator());
        final Shapes built = c.shapes.build();
        final Camera camera = scene.getCamera();
        final PinholeCamera pinhole = Own.is(camera) && camera.getClass() == PerspectiveCamera.class
                ? new PinholeCamera(point(((PerspectiveCamera) camera).position()), ((PerspectiveCamera) camera).frame())
                : null;
        final Color bg = scene.getBackground();
        final EngineScene engine = new EngineScene(built, c.materials.materials(),
                Arrays.copyOf(c.sourceMaterial, c.sourceObj.size()), Arrays.copyOf(c.sourceTwoSided, c.sourceObj.size()),
                c.sourceNormals.toArray(new CornerNormals[0]), c.sourceTextures.toArray(new CornerTextures[0]), lights,
                pinhole,
                new float[] { bg.x(), bg.y(), bg.z() });
        return new CompiledScene(scene, engine, c.sourceObj.toArray(new Obj[0]),
                c.sourcePrimitive.toArray(new FlatPrimitive[0]));
    }

    private static float[] point(final Point p) {
        return new float[] { p.x(), p.y(), p.z() };
    }

    /**
     * The classes (simple names, or "null") of whatever in the scene keeps it from being compiled: the
     * scene's own class unless it is the project's StandardScene, and every object, in search order,
     * that is not one of the project's containers or a StandardObj with one of its flat primitives, and
     * any light that is null or lacks a location or colour. Empty for a scene that compiles.
     */
    static Set<String> foreignClasses(final Scene scene) {
        final Set<String> foreign = new LinkedHashSet<>();
        if (!(scene instanceof StandardScene) || !Own.is(scene)) {
            foreign.add(name(scene));
            return foreign;
        }
        walk(((StandardScene) scene).getAccelerator(), o -> {
        }, p -> foreign.add(name(Own.is(p) && p.getClass() == StandardObj.class ? ((StandardObj) p).getPrimitive() : p)));
        // The course takes such a light and fails only where a shader asks it; the course's path does the same.
        if (scene.getLightSources() == null)
            foreign.add("null light list");
        else
            for (final LightSource light : scene.getLightSources())
                if (light == null || light.getLocation() == null || light.getColor() == null)
                    foreign.add(light == null ? "null light" : name(light) + " without "
                            + (light.getLocation() == null ? "a location" : "a colour"));
        return foreign;
    }

    private static String name(final Object o) {
        return o == null ? "null" : o.getClass().getSimpleName();
    }

    /**
     * Visits everything reachable from root depth first, each container's objects in list order: the
     * shaded flat primitives to flat, anything else to other.
     */
    private static void walk(final Primitive root, final Consumer<StandardObj> flat, final Consumer<Primitive> other) {
        // A list for a stack, as containers may hold nulls (the course's take them).
        final List<Primitive> pending = new ArrayList<>();
        pending.add(root);
        while (!pending.isEmpty()) {
            final Primitive p = pending.remove(pending.size() - 1);
            if (Own.is(p) && p.getClass() == SimpleAccelerator.class)
                pushReversed(((SimpleAccelerator) p).getObjects(), pending);
            else if (Own.is(p) && p.getClass() == BVH.class)
                pushReversed(((BVH) p).getObjects(), pending);
            else if (Own.is(p) && p.getClass() == StandardObj.class && flatOwn(((StandardObj) p).getPrimitive()))
                flat.accept((StandardObj) p);
            else
                other.accept(p);
        }
    }

    private void collect(final Primitive root) {
        walk(root, this::flat, p -> {
            throw new IllegalStateException("a scene with an object of another class was compiled: " + name(p));
        });
    }

    /** Whether the primitive is one of the project's flat primitives, also inside any two-sided wrappers. */
    private static boolean flatOwn(final Primitive p) {
        Primitive shaped = p;
        while (shaped instanceof TwoSided && Own.is(shaped))
            shaped = ((TwoSided) shaped).inner();
        return shaped instanceof FlatPrimitive && Own.is(shaped);
    }

    /** Pushes the objects so that the first is popped first. */
    private static void pushReversed(final List<Obj> objects, final List<Primitive> pending) {
        for (int i = objects.size() - 1; i >= 0; i--)
            pending.add(objects.get(i));
    }

    /** A shaded flat primitive; a two-sided one becomes its inner primitive's shapes, flagged. */
    private void flat(final StandardObj o) {
        final FlatPrimitive primitive = (FlatPrimitive) o.getPrimitive();
        FlatPrimitive shaped = primitive;
        while (shaped instanceof TwoSided)
            shaped = ((TwoSided) shaped).inner();
        addSource(o, primitive, materials.of(o.getShader()), shaped != primitive, cornerNormals(shaped),
                cornerTextures(shaped));
        final PartOrder order = CourseBvhOrder.of(shaped);
        if (order != null)
            shapes.partOrder(order);
        shaped.flatten(sink);
    }

    /** A smooth-shaded mesh's corner normals, for the engine; null for anything shaded flat. */
    private static CornerNormals cornerNormals(final FlatPrimitive p) {
        if (!(p instanceof MeshPrimitive) || !((MeshPrimitive) p).mesh().hasNormals())
            return null;
        final TriangleMesh mesh = ((MeshPrimitive) p).mesh();
        final int[] corners = new int[3 * mesh.triangleCount()];
        for (int t = 0; t < mesh.triangleCount(); t++)
            for (int c = 0; c < 3; c++)
                corners[3 * t + c] = mesh.isSmooth(t) ? mesh.cornerNormal(t, c) : -1;
        return new CornerNormals(mesh.normals(), corners);
    }

    /** A mesh's corner texture coordinates, for the engine; null for anything without. */
    private static CornerTextures cornerTextures(final FlatPrimitive p) {
        if (!(p instanceof MeshPrimitive) || ((MeshPrimitive) p).mesh().texturedTriangles() == 0)
            return null;
        final TriangleMesh mesh = ((MeshPrimitive) p).mesh();
        final int[] corners = new int[3 * mesh.triangleCount()];
        for (int t = 0; t < mesh.triangleCount(); t++)
            for (int c = 0; c < 3; c++)
                corners[3 * t + c] = mesh.isTextured(t) ? mesh.cornerTexture(t, c) : -1;
        return new CornerTextures(mesh.textureCoordinates(), corners);
    }

    private void addSource(final Obj obj, final FlatPrimitive primitive, final int material, final boolean twoSided,
            final CornerNormals normals, final CornerTextures textures) {
        final int source = shapes.source();
        sourceObj.add(obj);
        sourcePrimitive.add(primitive);
        sourceNormals.add(normals);
        sourceTextures.add(textures);
        if (source == sourceMaterial.length) {
            sourceMaterial = Arrays.copyOf(sourceMaterial, 2 * source);
            sourceTwoSided = Arrays.copyOf(sourceTwoSided, 2 * source);
        }
        sourceMaterial[source] = material;
        sourceTwoSided[source] = twoSided;
    }
}
