package raytracer.engine;

import raytracer.kernel.TriangleKernel;

/**
 * One thread's state for searching {@link Shapes}: the prepared ray, the traversal stack, and the
 * result of the last search (which shape, at what distance, with which surface parameters). Reused
 * for every ray, so searching allocates nothing; a query must not be shared between threads.
 */
public final class Query {

    /**
     * Whether searches count their box and triangle tests, for the benchmark: only in a JVM started
     * with {@code -Draytracer.countSearchTests=true}. A static final constant, so that with counting
     * off the JIT drops the counting code and timed runs do not pay for it (counting slows every
     * search: docs/engine.md); the benchmark counts in a JVM of its own.
     */
    public static final boolean COUNTING = Boolean.getBoolean("raytracer.countSearchTests");

    final TriangleKernel.PreparedRay ray = new TriangleKernel.PreparedRay();
    final float[] out = new float[3];
    final int[] stack;
    final float[] entries;
    /** The cell range a search through {@link RadialBins} looks in. */
    final int[] cells = new int[4];
    /** The inverse direction and the box sides it enters first, for box tests; see {@link #boxSetup}. */
    float ix, iy, iz;
    int nx, ny, nz;
    private boolean boxReady;

    /** The kind of shape found; null for none. */
    Kind kind;
    int index;
    float t, u, v;
    /** Box and triangle tests of every search of this query so far, when {@link #COUNTING}. */
    long boxTests, triangleTests;

    /** The planes' heights above the origin whose float bits are heightsX, Y, Z (when haveHeights). */
    final double[] planeHeights;
    int heightsX, heightsY, heightsZ;
    boolean haveHeights;

    Query(final int depth, final int planes) {
        stack = new int[Math.max(1, depth + 1)];
        entries = new float[stack.length];
        planeHeights = new double[planes];
    }

    /** Prepares the ray o + t·d (d of unit length) for the next search. */
    public Query set(final float ox, final float oy, final float oz, final float dx, final float dy, final float dz) {
        ray.set(ox, oy, oz, dx, dy, dz);
        boxReady = false;
        kind = null;
        return this;
    }

    /**
     * Prepares the box tests, at a search's first one: rays answered from bins (most camera and
     * shadow rays) test no box, and three divisions are a tenth of such a ray's time.
     */
    void boxSetup() {
        if (boxReady)
            return;
        boxReady = true;
        // As the course's Ray.invDir computes them, without making the vector.
        ix = 1.0f / ray.dx();
        iy = 1.0f / ray.dy();
        iz = 1.0f / ray.dz();
        nx = ix < 0 ? 3 : 0;
        ny = iy < 0 ? 4 : 1;
        nz = iz < 0 ? 5 : 2;
    }

    public float ox() {
        return ray.ox();
    }

    public float oy() {
        return ray.oy();
    }

    public float oz() {
        return ray.oz();
    }

    public float dx() {
        return ray.dx();
    }

    public float dy() {
        return ray.dy();
    }

    public float dz() {
        return ray.dz();
    }

    /** Box tests of this query's searches so far (0 unless {@link #COUNTING}). */
    public long boxTests() {
        return boxTests;
    }

    /** Triangle tests of this query's searches so far (0 unless {@link #COUNTING}). */
    public long triangleTests() {
        return triangleTests;
    }

    /** The kind of shape the last search found, or null where it found none. */
    public Kind kind() {
        return kind;
    }

    /** The found shape's index among the shapes of its kind. */
    public int index() {
        return index;
    }

    /** The distance of the hit found. */
    public float t() {
        return t;
    }

    /** A triangle hit's barycentric weights of its second and third vertex. */
    public float u() {
        return u;
    }

    public float v() {
        return v;
    }
}
