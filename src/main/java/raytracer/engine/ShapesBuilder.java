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

    private final Growing triangles = new Growing(9), spheres = new Growing(4), planes = new Growing(6);
    private final Tags triangleTags = new Tags(), sphereTags = new Tags(), planeTags = new Tags();
    private int sources = 0, part;
    private PartOrder[] partOrders = new PartOrder[16];

    /** A float array that grows by whole records. */
    private static final class Growing {
        final int record;
        float[] data;
        int count;

        Growing(final int record) {
            this.record = record;
            data = new float[record * 8];
        }

        int add() {
            if (record * (count + 1) > data.length)
                data = Arrays.copyOf(data, 2 * data.length);
            return record * count++;
        }

        float[] trimmed() {
            return Arrays.copyOf(data, record * count);
        }
    }

    /** Each shape's source and part number, for one kind of shape, in the order they were added. */
    private final class Tags {
        int[] source = new int[16], part = new int[16];
        int count;

        /** Tags the next shape with the current source and its next part number; returns the shape's index. */
        int add() {
            requireSource();
            if (count == source.length) {
                source = Arrays.copyOf(source, 2 * count);
                part = Arrays.copyOf(part, 2 * count);
            }
            source[count] = sources - 1;
            part[count] = ShapesBuilder.this.part++;
            return count++;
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
        triangleTags.add();
        final int k = triangles.add();
        final float[] t = triangles.data;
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
        sphereTags.add();
        final int k = spheres.add();
        final float[] s = spheres.data;
        s[k] = cx;
        s[k + 1] = cy;
        s[k + 2] = cz;
        s[k + 3] = r;
    }

    /** A plane through s with unit normal n. */
    public void plane(final float sx, final float sy, final float sz, final float nx, final float ny, final float nz) {
        planeTags.add();
        final int k = planes.add();
        final float[] p = planes.data;
        p[k] = sx;
        p[k + 1] = sy;
        p[k + 2] = sz;
        p[k + 3] = nx;
        p[k + 4] = ny;
        p[k + 5] = nz;
    }

    /** The shapes collected, the bounded ones (triangles and spheres) in one tree. */
    public Shapes build() {
        final int nt = triangles.count, ns = spheres.count;
        final int n = nt + ns;
        final float[] boxes = new float[6 * n];
        final float[] t = triangles.data;
        for (int i = 0; i < nt; i++)
            for (int a = 0; a < 3; a++) {
                final int k = 9 * i + a;
                boxes[6 * i + a] = Math.min(t[k], Math.min(t[k + 3], t[k + 6]));
                boxes[6 * i + 3 + a] = Math.max(t[k], Math.max(t[k + 3], t[k + 6]));
            }
        final float[] s = spheres.data;
        for (int i = 0; i < ns; i++)
            for (int a = 0; a < 3; a++) {
                boxes[6 * (nt + i) + a] = s[4 * i + a] - s[4 * i + 3];
                boxes[6 * (nt + i) + 3 + a] = s[4 * i + a] + s[4 * i + 3];
            }
        final FlatBvh bvh = n == 0 ? null : FlatBvh.build(boxes, n);
        return new Shapes(this, bvh);
    }

    // What Shapes takes over, in the order the builder collected it.

    float[] triangles() {
        return triangles.data;
    }

    int triangleCount() {
        return triangles.count;
    }

    int[] triangleSource() {
        return triangleTags.source;
    }

    int[] trianglePart() {
        return triangleTags.part;
    }

    float[] spheres() {
        return spheres.data;
    }

    int sphereCount() {
        return spheres.count;
    }

    int[] sphereSource() {
        return sphereTags.source;
    }

    int[] spherePart() {
        return sphereTags.part;
    }

    float[] planes() {
        return planes.trimmed();
    }

    int[] planeSource() {
        return Arrays.copyOf(planeTags.source, planeTags.count);
    }

    int[] planePart() {
        return Arrays.copyOf(planeTags.part, planeTags.count);
    }

    int sources() {
        return sources;
    }

    PartOrder[] partOrders() {
        return Arrays.copyOf(partOrders, sources);
    }
}
