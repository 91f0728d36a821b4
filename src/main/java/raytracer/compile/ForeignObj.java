package raytracer.compile;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.engine.ForeignShape;
import raytracer.engine.Query;
import raytracer.geom.Primitive;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * An object the engine does not know, searched through its own {@code hit} as the course's
 * SimpleAccelerator asks it (reporting itself, if it is an {@link Obj}); its hits are offered whole.
 */
final class ForeignObj implements ForeignShape {

    private final Primitive primitive;
    private final Obj reported;

    ForeignObj(final Primitive primitive) {
        this.primitive = primitive;
        this.reported = primitive instanceof Obj ? (Obj) primitive : null;
    }

    @Override
    public float hit(final Query q, final float tmin, final float tmax) {
        final Ray ray = q.rayObject() instanceof Ray ? (Ray) q.rayObject()
                : new Ray(new Point(q.ox(), q.oy(), q.oz()), new Vec3(q.dx(), q.dy(), q.dz()));
        final Hit h = primitive.hit(ray, reported, tmin, tmax);
        if (!h.hits())
            return Float.NaN;
        q.offer(h);
        return h.getParameter();
    }
}
