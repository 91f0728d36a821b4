package raytracer.compile;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.core.Trace;
import raytracer.core.def.BVH;
import raytracer.engine.PartOrder;
import raytracer.geom.BBox;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.GeometrySink;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.mesh.MeshPrimitive;

/**
 * How a whole mesh's triangles win ties: in the order the course's BVH of them tries them, the BVH
 * that OBJReader and {@code buildBVH} make of the same file. A model rendered as one mesh then
 * shows exactly what the course's way of holding it shows, even where a ray runs through an edge
 * that two of its triangles share. The order is worked out with the course's own BVH, on stand-ins
 * with the triangles' boxes, the first time two triangles of the mesh tie.
 */
final class CourseBvhOrder {

    private CourseBvhOrder() {
    }

    /** The tie order of the primitive's parts, or null where their numbering is the order. */
    static PartOrder of(final FlatPrimitive primitive) {
        return primitive instanceof MeshPrimitive ? new PartOrder(() -> ranks(primitive)) : null;
    }

    /** A triangle as the course's BVH sees it: its box. */
    private static final class Part implements Obj {
        final int index;
        private final BBox box;

        Part(final int index, final BBox box) {
            this.index = index;
            this.box = box;
        }

        @Override
        public BBox bbox() {
            return box;
        }

        @Override
        public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
            throw new UnsupportedOperationException("a stand-in for ordering is never searched");
        }

        @Override
        public Color shade(final Hit hit, final Trace trace) {
            throw new UnsupportedOperationException("a stand-in for ordering is never shaded");
        }
    }

    private static int[] ranks(final FlatPrimitive primitive) {
        final List<Part> parts = new ArrayList<>();
        primitive.flatten(new GeometrySink() {
            @Override
            public void triangle(final float ax, final float ay, final float az, final float bx, final float by,
                    final float bz, final float cx, final float cy, final float cz) {
                final Point a = new Point(ax, ay, az), b = new Point(bx, by, bz), c = new Point(cx, cy, cz);
                // The course triangle's box.
                parts.add(new Part(parts.size(), BBox.create(a.min(b, c), a.max(b, c))));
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
        final BVH bvh = new BVH();
        parts.forEach(bvh::add);
        bvh.buildBVH();
        final int[] ranks = new int[parts.size()];
        int next = 0;
        final Deque<Obj> pending = new ArrayDeque<>();
        pending.push(bvh);
        while (!pending.isEmpty()) {
            final Obj o = pending.pop();
            if (o instanceof BVH) {
                final List<Obj> children = ((BVH) o).getObjects();
                for (int i = children.size() - 1; i >= 0; i--)
                    pending.push(children.get(i));
            } else {
                ranks[((Part) o).index] = next++;
            }
        }
        return ranks;
    }
}
