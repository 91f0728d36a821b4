package raytracer.engine;

import java.util.Arrays;

import raytracer.accel.FlatBvh;
import raytracer.core.Hit;
import raytracer.core.Obj;
import raytracer.geom.BBox;
import raytracer.geom.FlatPrimitive;
import raytracer.kernel.BoxKernel;
import raytracer.kernel.PlaneKernel;
import raytracer.kernel.SphereKernel;
import raytracer.kernel.TriangleKernel;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * Compiled geometry: every shape of a primitive graph in flat arrays, bounded ones under one
 * {@link FlatBvh}, unbounded ones (planes, and unknown objects with infinite boxes) tested first so
 * that their distance bounds the tree search. Built by {@link GeometryBuilder}; safe for concurrent
 * queries (each thread has its own traversal state).
 */
public final class Geometry {

    /** Kinds of leaf entries; planes are never in leaves, but can be the best candidate. */
    static final int TRIANGLE = 0, SPHERE = 1, OPAQUE = 2, PLANE = 3;
    private static final int KIND_SHIFT = 30, INDEX_MASK = (1 << KIND_SHIFT) - 1;
    private static final int NONE = -1;
    /** Floats per node. */
    private static final int NODE = 8;

    /** Triangles in leaf order, 9 floats each, and their number in the order they were added. */
    private final float[] triangles;
    private final int[] triangleNumber;
    /** Spheres in leaf order (centre, radius) and their source. */
    private final float[] spheres;
    private final int[] sphereSource;
    /** Bounded objects of unknown classes, in leaf order. */
    private final Obj[] opaque;
    /** Leaf entries: kind in the top bits, index into that kind's arrays below. */
    private final int[] items;
    /**
     * The tree's nodes, 8 floats each: the box (min x, y, z, max x, y, z), then the node's child and
     * info fields of {@link FlatBvh} as float bits. Interleaved, a node is one half of a cache line,
     * and a first child usually shares its parent's line.
     */
    private final float[] nodes;
    private final int nodeCount;
    private final int depth;
    /** Planes (support point, normal) and their source; unbounded unknown objects. */
    private final float[] planes;
    private final int[] planeSource;
    private final Obj[] unbounded;
    /** Where shapes came from: the reporting object, its primitive, and its first triangle's number. */
    private final Obj[] sourceObj;
    private final FlatPrimitive[] sourcePrimitive;
    private final int[] sourceFirstTriangle;
    private final BBox bbox;

    private final ThreadLocal<Traversal> traversal;

    Geometry(final float[] triangles, final int[] triangleNumber, final float[] spheres, final int[] sphereSource,
            final Obj[] opaque, final int[] items, final FlatBvh bvh, final float[] planes, final int[] planeSource,
            final Obj[] unbounded, final Obj[] sourceObj, final FlatPrimitive[] sourcePrimitive,
            final int[] sourceFirstTriangle, final BBox bbox) {
        this.triangles = triangles;
        this.triangleNumber = triangleNumber;
        this.spheres = spheres;
        this.sphereSource = sphereSource;
        this.opaque = opaque;
        this.items = items;
        this.nodeCount = bvh == null ? 0 : bvh.nodes;
        this.nodes = new float[NODE * nodeCount];
        for (int i = 0; i < nodeCount; i++) {
            System.arraycopy(bvh.bounds, 6 * i, nodes, NODE * i, 6);
            nodes[NODE * i + 6] = Float.intBitsToFloat(bvh.child[i]);
            nodes[NODE * i + 7] = Float.intBitsToFloat(bvh.info[i]);
        }
        this.depth = bvh == null ? 0 : bvh.depth;
        this.planes = planes;
        this.planeSource = planeSource;
        this.unbounded = unbounded;
        this.sourceObj = sourceObj;
        this.sourcePrimitive = sourcePrimitive;
        this.sourceFirstTriangle = sourceFirstTriangle;
        this.bbox = bbox;
        this.traversal = ThreadLocal.withInitial(() -> new Traversal(depth));
    }

    static int item(final int kind, final int index) {
        return kind << KIND_SHIFT | index;
    }

    /** The box around everything; {@link BBox#INF} when there are unbounded shapes. */
    public BBox bbox() {
        return bbox;
    }

    public int triangleCount() {
        return triangles.length / 9;
    }

    public int sphereCount() {
        return spheres.length / 4;
    }

    public int planeCount() {
        return planes.length / 6;
    }

    public int opaqueCount() {
        return opaque.length + unbounded.length;
    }

    public int nodeCount() {
        return nodeCount;
    }

    public int depth() {
        return depth;
    }

    /** Bytes held by the compiled arrays (object headers and references to shared objects aside). */
    public long bytes() {
        return 4L * (triangles.length + triangleNumber.length + spheres.length + sphereSource.length + items.length
                + nodes.length + planes.length + planeSource.length
                + sourceFirstTriangle.length) + 4L * (opaque.length + unbounded.length + 2 * sourceObj.length);
    }

    /** Per-thread search state: the prepared ray, a stack, and the best candidate so far. */
    private static final class Traversal {
        final TriangleKernel.PreparedRay ray = new TriangleKernel.PreparedRay();
        final float[] out = new float[3];
        final int[] stack;
        final float[] entries;
        float ix, iy, iz;
        int nx, ny, nz;
        int bestKind, bestIndex;
        float bestU, bestV;
        Hit bestOpaque;

        Traversal(final int depth) {
            stack = new int[Math.max(1, depth + 1)];
            entries = new float[stack.length];
        }

        /**
         * Takes the ray's numbers only: storing the ray itself in this long-lived object would cost a
         * garbage-collector write barrier per ray, which both threads then contend for.
         */
        void prepare(final Ray r) {
            final Point o = r.base();
            final Vec3 d = r.dir();
            ray.set(o.x(), o.y(), o.z(), d.x(), d.y(), d.z());
            // As Ray.invDir() computes them, without making the vector.
            ix = 1.0f / d.x();
            iy = 1.0f / d.y();
            iz = 1.0f / d.z();
            nx = ix < 0 ? 3 : 0;
            ny = iy < 0 ? 4 : 1;
            nz = iz < 0 ? 5 : 2;
            bestKind = NONE;
            bestOpaque = null;
        }
    }

    /**
     * The nearest hit in [tmin, tmax], reporting the objects the course's path would report; shapes
     * compiled without an object (see {@link GeometryBuilder#build(FlatPrimitive, Obj)}) report obj.
     */
    public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
        final Traversal s = traversal.get();
        s.prepare(ray);
        final float t = search(s, ray, tmin, tmax, false);
        switch (s.bestKind) {
            case NONE:
                return Hit.No.get();
            case OPAQUE:
                return s.bestOpaque;
            default:
                return record(ray, obj, s, t);
        }
    }

    /** Whether anything is hit at a distance in [tmin, tmax]; stops at the first blocker. */
    public boolean occluded(final Ray ray, final float tmin, final float tmax) {
        final Traversal s = traversal.get();
        s.prepare(ray);
        search(s, ray, tmin, tmax, true);
        return s.bestKind != NONE;
    }

    private float entry(final int b, final int nx, final int ny, final int nz, final float ox, final float oy,
            final float oz, final float ix, final float iy, final float iz, final float tmin, final float tmax) {
        return BoxKernel.entry(nodes, b, nx, ny, nz, ox, oy, oz, ix, iy, iz, tmin, tmax);
    }

    /** The course's hit object for the best candidate, built once. */
    private Hit record(final Ray ray, final Obj obj, final Traversal s, final float t) {
        if (s.bestKind == TRIANGLE) {
            final int number = triangleNumber[s.bestIndex];
            int src = Arrays.binarySearch(sourceFirstTriangle, number);
            if (src < 0)
                src = -src - 2;
            // Sources that hold no triangle share a first number with the next one: take the last.
            while (src + 1 < sourceFirstTriangle.length && sourceFirstTriangle[src + 1] == sourceFirstTriangle[src])
                src++;
            return sourcePrimitive[src].hitAt(ray, reported(src, obj), number - sourceFirstTriangle[src], t, s.bestU,
                    s.bestV);
        }
        final int src = s.bestKind == SPHERE ? sphereSource[s.bestIndex] : planeSource[s.bestIndex];
        return sourcePrimitive[src].hitAt(ray, reported(src, obj), 0, t, 0, 0);
    }

    private Obj reported(final int source, final Obj obj) {
        return sourceObj[source] != null ? sourceObj[source] : obj;
    }

    /**
     * Finds the nearest candidate (or, if any, the first) in [tmin, tmax]; leaves it in s and
     * returns its distance.
     */
    private float search(final Traversal s, final Ray ray, final float tmin, float tmax, final boolean any) {
        final TriangleKernel.PreparedRay r = s.ray;
        for (int p = 0; p < planes.length; p += 6) {
            final float t = PlaneKernel.intersect(r.ox(), r.oy(), r.oz(), r.dx(), r.dy(), r.dz(), planes[p], planes[p + 1],
                    planes[p + 2], planes[p + 3], planes[p + 4], planes[p + 5], tmin, tmax);
            if (t == t) {
                tmax = t;
                s.bestKind = PLANE;
                s.bestIndex = p / 6;
                if (any)
                    return t;
            }
        }
        for (final Obj o : unbounded)
            if (opaque(s, o, ray, tmin, tmax)) {
                tmax = s.bestOpaque.getParameter();
                if (any)
                    return tmax;
            }
        if (nodeCount == 0)
            return tmax;
        return searchTree(s, ray, tmin, tmax, any);
    }

    /** Asks an object the compiler does not know; a hit becomes the best candidate. */
    private static boolean opaque(final Traversal s, final Obj o, final Ray ray, final float tmin, final float tmax) {
        final Hit h = o.hit(ray, null, tmin, tmax);
        if (!h.hits())
            return false;
        s.bestKind = OPAQUE;
        s.bestOpaque = h;
        return true;
    }

    /** The tree part of {@link #search}. */
    private float searchTree(final Traversal s, final Ray ray, final float tmin, float tmax, final boolean any) {
        final TriangleKernel.PreparedRay r = s.ray;
        final int[] stack = s.stack;
        final float[] entries = s.entries;
        final float[] out = s.out;
        final float ox = r.ox(), oy = r.oy(), oz = r.oz(), ix = s.ix, iy = s.iy, iz = s.iz;
        final int nx = s.nx, ny = s.ny, nz = s.nz;
        if (entry(0, nx, ny, nz, ox, oy, oz, ix, iy, iz, tmin, tmax) == BoxKernel.MISS)
            return tmax;
        // Every node on the stack (and the current one) has a box the ray enters; children are tested
        // before they are visited, the nearer first, and a kept one is dropped once tmax passes it.
        int top = 0;
        int node = 0;
        while (true) {
            final int c = Float.floatToRawIntBits(nodes[NODE * node + 6]);
            if (c >= 0) {
                final int first = node + 1;
                final float tFirst = entry(NODE * first, nx, ny, nz, ox, oy, oz, ix, iy, iz, tmin, tmax);
                final float tSecond = entry(NODE * c, nx, ny, nz, ox, oy, oz, ix, iy, iz, tmin, tmax);
                if (tFirst != BoxKernel.MISS) {
                    if (tSecond != BoxKernel.MISS) {
                        final boolean firstNearer = tFirst <= tSecond;
                        stack[top] = firstNearer ? c : first;
                        entries[top++] = firstNearer ? tSecond : tFirst;
                        node = firstNearer ? first : c;
                    } else {
                        node = first;
                    }
                    continue;
                }
                if (tSecond != BoxKernel.MISS) {
                    node = c;
                    continue;
                }
            } else {
                for (int i = -1 - c, end = i + Float.floatToRawIntBits(nodes[NODE * node + 7]); i < end; i++) {
                    final int item = items[i];
                    final int index = item & INDEX_MASK;
                    switch (item >>> KIND_SHIFT) {
                        case TRIANGLE:
                            if (TriangleKernel.intersect(r, triangles, 9 * index, tmin, tmax, out)) {
                                tmax = out[TriangleKernel.T];
                                s.bestKind = TRIANGLE;
                                s.bestIndex = index;
                                s.bestU = out[TriangleKernel.U];
                                s.bestV = out[TriangleKernel.V];
                                if (any)
                                    return tmax;
                            }
                            break;
                        case SPHERE: {
                            final int k = 4 * index;
                            final float t = SphereKernel.intersect(ox, oy, oz, r.dx(), r.dy(), r.dz(), spheres[k],
                                    spheres[k + 1], spheres[k + 2], spheres[k + 3], tmin, tmax);
                            if (t == t) {
                                tmax = t;
                                s.bestKind = SPHERE;
                                s.bestIndex = index;
                                if (any)
                                    return tmax;
                            }
                            break;
                        }
                        default:
                            if (opaque(s, opaque[index], ray, tmin, tmax)) {
                                tmax = s.bestOpaque.getParameter();
                                if (any)
                                    return tmax;
                            }
                    }
                }
            }
            do {
                if (top == 0)
                    return tmax;
                node = stack[--top];
            } while (entries[top] > tmax);
        }
    }
}
