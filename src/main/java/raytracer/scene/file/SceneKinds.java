package raytracer.scene.file;

import java.util.List;

/** Every kind of material and shape a scene file can hold, in the order error messages list them. */
final class SceneKinds {

    private SceneKinds() {
    }

    static final List<MaterialKind> MATERIALS = List.of(new ColorMaterial(), new CheckerboardMaterial(),
            new PhongMaterial());

    static final List<ShapeKind> SHAPES = List.of(new SphereShape(), new PlaneShape(), new TriangleShape(),
            new MeshShape());

    static List<String> materialKeys() {
        return MATERIALS.stream().map(MaterialKind::key).toList();
    }

    static List<String> shapeKeys() {
        return SHAPES.stream().map(ShapeKind::key).toList();
    }
}
