package raytracer.compile;

import raytracer.core.Hit;
import raytracer.engine.ForeignShape;
import raytracer.engine.Query;
import raytracer.geom.Primitive;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/** An object the engine does not know, searched through its own {@code hit}; its hits are offered whole. */
final class ForeignObj implements ForeignShape {

    private final Primitive primitive;

    ForeignObj(final Primitive primitive) {
        this.primitive = primitive;
    }

    @Override
    public float hit(final Query q, final float tmin, final float tmax) {
        final Ray ray = q.rayObject() instanceof Ray ? (Ray) q.rayObject()
                : new Ray(new Point(q.ox(), q.oy(), q.oz()), new Vec3(q.dx(), q.dy(), q.dz()));
        final Hit h = primitive.hit(ray, null, tmin, tmax);
        if (!h.hits())
            return Float.NaN;
        q.offer(h);
        return h.getParameter();
    }
}
