package raytracer.primitive;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.engine.PartOrder;
import raytracer.engine.Query;
import raytracer.engine.Shapes;
import raytracer.engine.ShapesBuilder;
import raytracer.geom.GeometrySink;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * A mesh's triangles under one engine tree, for a {@link MeshPrimitive} that is asked for hits
 * itself (outside a compiled scene); its hits are the primitive's own, reporting the object the
 * query names.
 */
final class MeshSearch {

    private final MeshPrimitive primitive;
    private final Shapes shapes;
    private final ThreadLocal<Query> queries;

    MeshSearch(final MeshPrimitive primitive) {
        final ShapesBuilder b = new ShapesBuilder();
        b.source();
        final PartOrder order = CourseBvhOrder.of(primitive);
        if (order != null)
            b.partOrder(order);
        primitive.flatten(new GeometrySink() {
            @Override
            public void triangle(final float ax, final float ay, final float az, final float bx, final float by,
                    final float bz, final float cx, final float cy, final float cz) {
                b.triangle(ax, ay, az, bx, by, bz, cx, cy, cz);
            }

            @Override
            public void sphere(final float cx, final float cy, final float cz, final float r) {
                throw new IllegalStateException("a mesh describes only triangles");
            }

            @Override
            public void plane(final float sx, final float sy, final float sz, final float nx, final float ny,
                    final float nz) {
                throw new IllegalStateException("a mesh describes only triangles");
            }
        });
        this.primitive = primitive;
        this.shapes = b.build();
        this.queries = ThreadLocal.withInitial(shapes::query);
    }

    /** The nearest hit in [tmin, tmax]; of equal distances, the one the tie rule picks (see {@link Shapes}). */
    Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        final Point o = ray.base();
        final Vec3 d = ray.dir();
        final Query q = queries.get().set(o.x(), o.y(), o.z(), d.x(), d.y(), d.z());
        if (!shapes.nearest(q, tmin, tmax))
            return Hit.No.get();
        return primitive.hitAt(ray, obj, shapes.part(q.kind(), q.index()), q.t(), q.u(), q.v());
    }
}
