package raytracer.engine;

import java.util.Arrays;

import raytracer.accel.FlatBvh;

/**
 * Collects shapes for {@link Shapes}. Shapes come in sources (one source per object of the scene
 * the shapes describe); {@link #source()} starts the next one, and its shapes are numbered from 0
 * (their part numbers). Sources must be started in the order the scene's own search visits its
 * objects: on equal distances the earlier source wins, as there (see {@link Shapes}).
 */
public final class ShapesBuilder {

    private static final Kind[] KINDS = Kind.values();

    /** Per kind (by ordinal), its shapes' floats and each shape's source and part number. */
    private final Growing[] data = new Growing[KINDS.length];
    private final Tags[] tags = new Tags[KINDS.length];
    private int sources = 0, part;
    private PartOrder[] partOrders = new PartOrder[16];

    public ShapesBuilder() {
        for (final Kind k : KINDS) {
            data[k.ordinal()] = new Growing(k.floats);
            tags[k.ordinal()] = new Tags();
        }
    }

    /** A float array that grows by whole records. */
    private static final class Growing {
        final int record;
        float[] data;
        int count;

        Growing(final int record) {
            this.record = record;
            data = new float[record * 8];
        }

        /** Makes room for one more record; returns where it starts. */
        int add() {
            if (record * (count + 1) > data.length)
                data = Arrays.copyOf(data, 2 * data.length);
            return record * count++;
        }
    }

    /** Each shape's source and part number, for one kind of shape, in the order they were added. */
    private final class Tags {
        int[] source = new int[16], part = new int[16];
        int count;

        /** Tags the next shape with the current source and its next part number. */
        void add() {
            requireSource();
            if (count == source.length) {
                source = Arrays.copyOf(source, 2 * count);
                part = Arrays.copyOf(part, 2 * count);
            }
            source[count] = sources - 1;
            part[count] = ShapesBuilder.this.part++;
            count++;
        }
    }

    /** Starts the next source; returns its number (0, 1, …). */
    public int source() {
        part = 0;
        return sources++;
    }

    /** Makes the current source's parts win ties in the given order instead of their numbering. */
    public void partOrder(final PartOrder order) {
        requireSource();
        if (sources > partOrders.length)
            partOrders = Arrays.copyOf(partOrders, Math.max(sources, 2 * partOrders.length));
        partOrders[sources - 1] = order;
    }

    /** The number of sources started. */
    public int sourceCount() {
        return sources;
    }

    private void requireSource() {
        if (sources == 0)
            throw new IllegalStateException("a shape needs a source: call source() first");
    }

    public void triangle(final float ax, final float ay, final float az, final float bx, final float by, final float bz,
            final float cx, final float cy, final float cz) {
        final int k = add(Kind.TRIANGLE);
        final float[] t = data(Kind.TRIANGLE);
        t[k] = ax;
        t[k + 1] = ay;
        t[k + 2] = az;
        t[k + 3] = bx;
        t[k + 4] = by;
        t[k + 5] = bz;
        t[k + 6] = cx;
        t[k + 7] = cy;
        t[k + 8] = cz;
    }

    public void sphere(final float cx, final float cy, final float cz, final float r) {
        final int k = add(Kind.SPHERE);
        final float[] s = data(Kind.SPHERE);
        s[k] = cx;
        s[k + 1] = cy;
        s[k + 2] = cz;
        s[k + 3] = r;
    }

    /** A plane through s with unit normal n. */
    public void plane(final float sx, final float sy, final float sz, final float nx, final float ny, final float nz) {
        final int k = add(Kind.PLANE);
        final float[] p = data(Kind.PLANE);
        p[k] = sx;
        p[k + 1] = sy;
        p[k + 2] = sz;
        p[k + 3] = nx;
        p[k + 4] = ny;
        p[k + 5] = nz;
    }

    /** Tags the next shape of the kind and makes room for it; returns where its floats start. */
    private int add(final Kind kind) {
        tags[kind.ordinal()].add();
        return data[kind.ordinal()].add();
    }

    /** The shapes collected, the bounded ones in one tree: each bounded kind's in turn, in the order added. */
    public Shapes build() {
        int n = 0;
        for (final Kind k : KINDS)
            if (k.bounded)
                n += count(k);
        final float[] boxes = new float[6 * n];
        int item = 0;
        for (final Kind k : KINDS)
            if (k.bounded)
                for (int i = 0; i < count(k); i++)
                    k.box(data[k.ordinal()].data, k.floats * i, boxes, 6 * item++);
        final FlatBvh bvh = n == 0 ? null : FlatBvh.build(boxes, n);
        return new Shapes(this, bvh);
    }

    // What Shapes takes over, in the order the builder collected it.

    /** The kind's shapes, {@link Kind#floats} each; may be longer than they need. */
    float[] data(final Kind kind) {
        return data[kind.ordinal()].data;
    }

    int count(final Kind kind) {
        return data[kind.ordinal()].count;
    }

    /** The source of each shape of the kind; may be longer than the count. */
    int[] source(final Kind kind) {
        return tags[kind.ordinal()].source;
    }

    /** The part number of each shape of the kind; may be longer than the count. */
    int[] part(final Kind kind) {
        return tags[kind.ordinal()].part;
    }

    int sources() {
        return sources;
    }

    PartOrder[] partOrders() {
        return Arrays.copyOf(partOrders, sources);
    }
}
