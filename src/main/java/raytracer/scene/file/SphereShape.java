package raytracer.scene.file;

import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;

/** {@code sphere: { center, radius }}: the course's sphere. */
final class SphereShape implements ShapeKind {

    @Override
    public String key() {
        return "sphere";
    }

    @Override
    public String example() {
        return "sphere: { center: [0, 1, 0], radius: 1 }";
    }

    @Override
    public Primitive read(final Section o, final SceneMeshes meshes) {
        final Section s = o.section("sphere", "center", "radius");
        final Primitive p = GeomFactory.createSphere(s.point("center"), s.number("radius"));
        s.done();
        return p;
    }
}
