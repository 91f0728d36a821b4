package raytracer.compile;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.engine.PartOrder;
import raytracer.engine.Query;
import raytracer.engine.Shapes;
import raytracer.engine.ShapesBuilder;
import raytracer.geom.FlatPrimitive;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * The shapes of one flat primitive under one tree, for primitives that search themselves that way
 * (a whole mesh); its hits are the primitive's own, reporting the object the query names.
 */
public final class CompiledPrimitive {

    private final FlatPrimitive primitive;
    private final Shapes shapes;
    private final ThreadLocal<Query> queries;

    private CompiledPrimitive(final FlatPrimitive primitive, final Shapes shapes) {
        this.primitive = primitive;
        this.shapes = shapes;
        this.queries = ThreadLocal.withInitial(shapes::query);
    }

    public static CompiledPrimitive of(final FlatPrimitive primitive) {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        final PartOrder order = CourseBvhOrder.of(primitive);
        if (order != null)
            b.partOrder(order);
        primitive.flatten(new ShapeSink(b));
        return new CompiledPrimitive(primitive, b.build());
    }

    /** The nearest hit in [tmin, tmax]; of equal distances, the one the tie rule picks (see {@link Shapes}). */
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        final Point o = ray.base();
        final Vec3 d = ray.dir();
        final Query q = queries.get().set(o.x(), o.y(), o.z(), d.x(), d.y(), d.z());
        if (!shapes.nearest(q, tmin, tmax))
            return Hit.No.get();
        return primitive.hitAt(ray, obj, shapes.part(q.kind(), q.index()), q.t(), q.u(), q.v());
    }
}
