package raytracer.scene.file;

import java.util.List;

import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;

/** {@code plane: { normal, point }} or {@code plane: { points: [a, b, c] }}: the course's plane, either way. */
final class PlaneShape implements ShapeKind {

    @Override
    public String key() {
        return "plane";
    }

    @Override
    public String example() {
        return "plane: { normal: [0, 1, 0], point: [0, 0, 0] }";
    }

    @Override
    public Primitive read(final Section o, final SceneMeshes meshes) {
        final Section s = o.section("plane", "normal", "point", "points");
        final Primitive p;
        if (s.has("points")) {
            final List<YamlNode> ps = s.list("points");
            if (ps.size() != 3)
                throw s.error("points", "should be 3 points, found " + ps.size());
            p = GeomFactory.createPlane(s.point(ps.get(0), "points"), s.point(ps.get(1), "points"),
                    s.point(ps.get(2), "points"));
        } else {
            p = GeomFactory.createPlane(s.vector("normal"), s.point("point"));
        }
        s.done();
        return p;
    }
}
