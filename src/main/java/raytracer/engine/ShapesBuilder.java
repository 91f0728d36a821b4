package raytracer.engine;

import java.util.Arrays;

import raytracer.accel.FlatBvh;

/**
 * Collects shapes for {@link Shapes}. Shapes come in sources (one source per object of the scene
 * the shapes describe); {@link #source()} starts the next one, and its shapes are numbered from 0
 * (their part numbers). Sources must be started in the order the scene's own search visits its
 * objects: on equal distances the later source wins, as there (see {@link Shapes}).
 */
public final class ShapesBuilder {

    private final Growing triangles = new Growing(9), spheres = new Growing(4), planes = new Growing(6),
            foreignBoxes = new Growing(6);
    private int[] triangleSource = new int[64], trianglePart = new int[64];
    private int[] sphereSource = new int[8], spherePart = new int[8];
    private int[] planeSource = new int[4], planePart = new int[4];
    private ForeignShape[] foreign = new ForeignShape[4];
    private int[] foreignSource = new int[4], foreignPart = new int[4];
    private boolean[] foreignBounded = new boolean[4];
    private int foreignCount;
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
        requireSource();
        final int n = triangles.count;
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
        if (n == triangleSource.length) {
            triangleSource = Arrays.copyOf(triangleSource, 2 * n);
            trianglePart = Arrays.copyOf(trianglePart, 2 * n);
        }
        triangleSource[n] = sources - 1;
        trianglePart[n] = part++;
    }

    public void sphere(final float cx, final float cy, final float cz, final float r) {
        requireSource();
        final int n = spheres.count;
        final int k = spheres.add();
        final float[] s = spheres.data;
        s[k] = cx;
        s[k + 1] = cy;
        s[k + 2] = cz;
        s[k + 3] = r;
        if (n == sphereSource.length) {
            sphereSource = Arrays.copyOf(sphereSource, 2 * n);
            spherePart = Arrays.copyOf(spherePart, 2 * n);
        }
        sphereSource[n] = sources - 1;
        spherePart[n] = part++;
    }

    /** A plane through s with unit normal n. */
    public void plane(final float sx, final float sy, final float sz, final float nx, final float ny, final float nz) {
        requireSource();
        final int n = planes.count;
        final int k = planes.add();
        final float[] p = planes.data;
        p[k] = sx;
        p[k + 1] = sy;
        p[k + 2] = sz;
        p[k + 3] = nx;
        p[k + 4] = ny;
        p[k + 5] = nz;
        if (n == planeSource.length) {
            planeSource = Arrays.copyOf(planeSource, 2 * n);
            planePart = Arrays.copyOf(planePart, 2 * n);
        }
        planeSource[n] = sources - 1;
        planePart[n] = part++;
    }

    /**
     * A shape searched through its own callback, with the box (min x, y, z, max x, y, z) around it;
     * a box that is not finite makes it an unbounded shape, tested before the tree like planes.
     */
    public void foreign(final ForeignShape shape, final float[] box) {
        requireSource();
        final int n = foreignCount++;
        if (n == foreign.length) {
            foreign = Arrays.copyOf(foreign, 2 * n);
            foreignSource = Arrays.copyOf(foreignSource, 2 * n);
            foreignPart = Arrays.copyOf(foreignPart, 2 * n);
            foreignBounded = Arrays.copyOf(foreignBounded, 2 * n);
        }
        foreign[n] = shape;
        foreignSource[n] = sources - 1;
        foreignPart[n] = part++;
        boolean finite = true;
        for (final float c : box)
            finite &= Float.isFinite(c);
        foreignBounded[n] = finite;
        final int k = foreignBoxes.add();
        System.arraycopy(box, 0, foreignBoxes.data, k, 6);
    }

    /** The shapes collected, with bounded ones in one tree. */
    public Shapes build() {
        final int nt = triangles.count, ns = spheres.count;
        int nf = 0;
        for (int f = 0; f < foreignCount; f++)
            if (foreignBounded[f])
                nf++;
        final int n = nt + ns + nf;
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
        final int[] boundedForeign = new int[nf];
        for (int f = 0, i = 0; f < foreignCount; f++)
            if (foreignBounded[f]) {
                System.arraycopy(foreignBoxes.data, 6 * f, boxes, 6 * (nt + ns + i), 6);
                boundedForeign[i++] = f;
            }
        final FlatBvh bvh = n == 0 ? null : FlatBvh.build(boxes, n);
        return new Shapes(this, bvh, boundedForeign);
    }

    // What Shapes takes over, in the order the builder collected it.

    float[] triangles() {
        return triangles.data;
    }

    int triangleCount() {
        return triangles.count;
    }

    int[] triangleSource() {
        return triangleSource;
    }

    int[] trianglePart() {
        return trianglePart;
    }

    float[] spheres() {
        return spheres.data;
    }

    int sphereCount() {
        return spheres.count;
    }

    int[] sphereSource() {
        return sphereSource;
    }

    int[] spherePart() {
        return spherePart;
    }

    float[] planes() {
        return planes.trimmed();
    }

    int[] planeSource() {
        return Arrays.copyOf(planeSource, planes.count);
    }

    int[] planePart() {
        return Arrays.copyOf(planePart, planes.count);
    }

    ForeignShape[] foreign() {
        return Arrays.copyOf(foreign, foreignCount);
    }

    int[] foreignSource() {
        return Arrays.copyOf(foreignSource, foreignCount);
    }

    int[] foreignPart() {
        return Arrays.copyOf(foreignPart, foreignCount);
    }

    boolean[] foreignBounded() {
        return Arrays.copyOf(foreignBounded, foreignCount);
    }

    int sources() {
        return sources;
    }

    PartOrder[] partOrders() {
        return Arrays.copyOf(partOrders, sources);
    }
}
