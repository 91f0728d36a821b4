package raytracer.scene.file;

import java.util.List;

import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;

/** {@code triangle: [a, b, c]}: the course's triangle; its clockwise side is the front. */
final class TriangleShape implements ShapeKind {

    @Override
    public String key() {
        return "triangle";
    }

    @Override
    public String example() {
        return "triangle: [[-1, 0.5, 0], [0, 2, 0], [1, 0.5, 0]]";
    }

    @Override
    public Primitive read(final Section o, final SceneMeshes meshes) {
        final List<YamlNode> ps = o.list("triangle");
        if (ps.size() != 3)
            throw o.error(o.get("triangle"), "triangle", "should be 3 points, found " + ps.size(), null);
        return GeomFactory.createTriangle(o.point(ps.get(0), "triangle"), o.point(ps.get(1), "triangle"),
                o.point(ps.get(2), "triangle"));
    }
}
