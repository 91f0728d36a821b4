package raytracer.scene.file;

import java.util.List;

/**
 * Every kind of material, shape and generated mesh a scene file can hold, in the order error
 * messages list them.
 */
final class SceneKinds {

    private SceneKinds() {
    }

    static final List<MaterialKind> MATERIALS = List.of(new ColorMaterial(), new CheckerboardMaterial(),
            new PhongMaterial(), new TextureMaterial());

    // Before SHAPES: the mesh shape's keys are read from it while SHAPES is made.
    static final List<MeshGenerator> GENERATORS = List.of(new BumpyBallGenerator(), new PebbleGenerator(),
            new OctahedronGenerator());

    static final List<ShapeKind> SHAPES = List.of(new SphereShape(), new PlaneShape(), new TriangleShape(),
            new MeshShape());

    /** The generators' names, for messages: "bumpy-ball, pebble or octahedron". */
    static String generatorNames() {
        final List<String> names = GENERATORS.stream().map(MeshGenerator::name).toList();
        return names.size() == 1 ? names.get(0)
                : String.join(", ", names.subList(0, names.size() - 1)) + " or " + names.get(names.size() - 1);
    }

    /** Every key a generator reads. */
    static List<String> generatorKeys() {
        return GENERATORS.stream().flatMap(g -> g.keys().stream()).distinct().toList();
    }

    static List<String> materialKeys() {
        return MATERIALS.stream().map(MaterialKind::key).toList();
    }

    static List<String> shapeKeys() {
        return SHAPES.stream().map(ShapeKind::key).toList();
    }
}
