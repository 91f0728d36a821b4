package raytracer.engine;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Deque;
import java.util.List;

import raytracer.accel.FlatBvh;
import raytracer.core.Obj;
import raytracer.core.def.BVH;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.BBox;
import raytracer.geom.FlatPrimitive;
import raytracer.geom.GeometrySink;
import raytracer.geom.Primitive;
import raytracer.math.Point;

/**
 * Compiles a primitive graph into a {@link Geometry}. The course's containers (SimpleAccelerator,
 * BVH) are opened and their contents merged into one tree; a {@link StandardObj} whose primitive is a
 * {@link FlatPrimitive} is copied shape by shape; everything else (other classes, and subclasses
 * that may behave differently) stays an opaque object that answers through its own {@code hit}.
 */
public final class GeometryBuilder implements GeometrySink {

    private float[] triangles = new float[9 * 64];
    private int triangleCount;
    private float[] spheres = new float[4 * 8];
    private final List<Integer> sphereSource = new ArrayList<>();
    private float[] planes = new float[6 * 4];
    private final List<Integer> planeSource = new ArrayList<>();
    private final List<Primitive> opaque = new ArrayList<>();
    private final List<Primitive> unbounded = new ArrayList<>();
    private final List<Obj> sourceObj = new ArrayList<>();
    private final List<FlatPrimitive> sourcePrimitive = new ArrayList<>();
    private final List<Integer> sourceFirstTriangle = new ArrayList<>();
    private int source;

    private GeometryBuilder() {
    }

    /** Compiles everything reachable from root; hits report what root's own hit would report. */
    public static Geometry build(final Primitive root) {
        final GeometryBuilder b = new GeometryBuilder();
        b.collect(root);
        return b.finish();
    }

    /**
     * Compiles the shapes of one flat primitive, reported as obj; with obj null, as whatever object
     * a query names.
     */
    public static Geometry build(final FlatPrimitive primitive, final Obj obj) {
        final GeometryBuilder b = new GeometryBuilder();
        b.add(primitive, obj);
        return b.finish();
    }

    private void collect(final Primitive root) {
        final Deque<Primitive> pending = new ArrayDeque<>();
        pending.push(root);
        while (!pending.isEmpty()) {
            final Primitive p = pending.pop();
            if (p.getClass() == SimpleAccelerator.class) {
                ((SimpleAccelerator) p).getObjects().forEach(pending::push);
            } else if (p.getClass() == BVH.class) {
                ((BVH) p).getObjects().forEach(pending::push);
            } else if (p.getClass() == StandardObj.class
                    && ((StandardObj) p).getPrimitive() instanceof FlatPrimitive) {
                add((FlatPrimitive) ((StandardObj) p).getPrimitive(), (StandardObj) p);
            } else {
                final BBox box = p.bbox();
                (box.getMin().isFinite() && box.getMax().isFinite() ? opaque : unbounded).add(p);
            }
        }
    }

    private void add(final FlatPrimitive primitive, final Obj obj) {
        source = sourceObj.size();
        sourceObj.add(obj);
        sourcePrimitive.add(primitive);
        sourceFirstTriangle.add(triangleCount);
        primitive.flatten(this);
    }

    @Override
    public void triangle(final float ax, final float ay, final float az, final float bx, final float by, final float bz,
            final float cx, final float cy, final float cz) {
        if (9 * triangleCount + 9 > triangles.length)
            triangles = Arrays.copyOf(triangles, 2 * triangles.length);
        final int k = 9 * triangleCount++;
        triangles[k] = ax;
        triangles[k + 1] = ay;
        triangles[k + 2] = az;
        triangles[k + 3] = bx;
        triangles[k + 4] = by;
        triangles[k + 5] = bz;
        triangles[k + 6] = cx;
        triangles[k + 7] = cy;
        triangles[k + 8] = cz;
    }

    @Override
    public void sphere(final float cx, final float cy, final float cz, final float r) {
        spheres = put(spheres, 4 * sphereSource.size(), cx, cy, cz, r);
        sphereSource.add(source);
    }

    @Override
    public void plane(final float sx, final float sy, final float sz, final float nx, final float ny, final float nz) {
        planes = put(planes, 6 * planeSource.size(), sx, sy, sz, nx, ny, nz);
        planeSource.add(source);
    }

    /** The values stored at {@code at}, in the array or, when it is full, a larger copy. */
    private static float[] put(final float[] array, final int at, final float... values) {
        final float[] a = at + values.length > array.length ? Arrays.copyOf(array, 2 * array.length + values.length)
                : array;
        System.arraycopy(values, 0, a, at, values.length);
        return a;
    }

    private Geometry finish() {
        final int nt = triangleCount, ns = sphereSource.size(), no = opaque.size(), n = nt + ns + no;
        final float[] boxes = new float[6 * n];
        for (int t = 0; t < nt; t++)
            for (int a = 0; a < 3; a++) {
                final int k = 9 * t + a;
                boxes[6 * t + a] = Math.min(triangles[k], Math.min(triangles[k + 3], triangles[k + 6]));
                boxes[6 * t + 3 + a] = Math.max(triangles[k], Math.max(triangles[k + 3], triangles[k + 6]));
            }
        for (int s = 0; s < ns; s++)
            for (int a = 0; a < 3; a++) {
                boxes[6 * (nt + s) + a] = spheres[4 * s + a] - spheres[4 * s + 3];
                boxes[6 * (nt + s) + 3 + a] = spheres[4 * s + a] + spheres[4 * s + 3];
            }
        for (int o = 0; o < no; o++) {
            final BBox box = opaque.get(o).bbox();
            for (int a = 0; a < 3; a++) {
                boxes[6 * (nt + ns + o) + a] = box.getMin().get(a);
                boxes[6 * (nt + ns + o) + 3 + a] = box.getMax().get(a);
            }
        }
        final FlatBvh bvh = n == 0 ? null : FlatBvh.build(boxes, n);

        // Store each kind in leaf order, so that a leaf's shapes are neighbours in memory.
        final float[] sortedTriangles = new float[9 * nt];
        final int[] triangleNumber = new int[nt];
        final float[] sortedSpheres = new float[4 * ns];
        final int[] sortedSphereSource = new int[ns];
        final Obj[] sortedOpaque = new Obj[no];
        final int[] items = new int[n];
        int t = 0, s = 0, o = 0;
        for (int i = 0; i < n; i++) {
            final int k = bvh.order[i];
            if (k < nt) {
                System.arraycopy(triangles, 9 * k, sortedTriangles, 9 * t, 9);
                triangleNumber[t] = k;
                items[i] = Geometry.item(Geometry.TRIANGLE, t++);
            } else if (k < nt + ns) {
                System.arraycopy(spheres, 4 * (k - nt), sortedSpheres, 4 * s, 4);
                sortedSphereSource[s] = sphereSource.get(k - nt);
                items[i] = Geometry.item(Geometry.SPHERE, s++);
            } else {
                sortedOpaque[o] = asObj(opaque.get(k - nt - ns));
                items[i] = Geometry.item(Geometry.OPAQUE, o++);
            }
        }
        final BBox box = !unbounded.isEmpty() || !planeSource.isEmpty() ? BBox.INF
                : n == 0 ? BBox.EMPTY
                        : BBox.create(new Point(bvh.bounds[0], bvh.bounds[1], bvh.bounds[2]),
                                new Point(bvh.bounds[3], bvh.bounds[4], bvh.bounds[5]));
        return new Geometry(sortedTriangles, triangleNumber, sortedSpheres, sortedSphereSource, sortedOpaque, items, bvh,
                Arrays.copyOf(planes, 6 * planeSource.size()), planeSource.stream().mapToInt(Integer::intValue).toArray(),
                unbounded.stream().map(GeometryBuilder::asObj).toArray(Obj[]::new), sourceObj.toArray(new Obj[0]),
                sourcePrimitive.toArray(new FlatPrimitive[0]),
                sourceFirstTriangle.stream().mapToInt(Integer::intValue).toArray(), box);
    }

    /** Opaque parts are searched through their hit; a bare primitive reports no object, as in the course. */
    private static Obj asObj(final Primitive p) {
        return p instanceof Obj ? (Obj) p : new BareObj(p);
    }
}
