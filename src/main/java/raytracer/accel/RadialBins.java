package raytracer.accel;

import java.util.Arrays;

/**
 * The bounded shapes of a scene binned by their direction as seen from one point, the centre: the
 * camera's pinhole, which every camera ray starts from, or a point light, which every shadow ray
 * towards it ends at (the item buffer of Weghorst, Hooper and Greenberg, 1984, and the light buffer
 * of Haines and Greenberg, 1986). A ray from or to the centre then tests the few shapes binned where
 * it points, nearest to the centre first, instead of descending the tree.
 *
 * <p><b>The projection.</b> Directions are projected onto a plane perpendicular to one axis k on one
 * side σ of the centre: p(X) = ((X − c)<sub>a</sub>, (X − c)<sub>b</sub>) / (σ(X − c)<sub>k</sub>),
 * a and b the other two axes. It is defined for every shape whose box lies beyond the centre on that
 * side; a box's image is within the box of its eight corners' images, since the projection maps
 * segments to segments where the denominator is positive. Every shape is binned into each cell its
 * image box meets, a triangle only into those its image meets (the triangle of its vertices' images),
 * each cell widened by a margin far above the rounding of these double computations (and of the
 * kernels' hit decisions, which are those of the exact shapes up to double rounding), relative to
 * the coordinates involved and to the grid's largest, which placing a point in a cell rounds by. Shapes not
 * beyond the centre (a box reaching the centre's side of the plane) are tested by every query.
 *
 * <p><b>Why the answer is the tree's.</b> A ray from the centre c with direction d reaches only
 * points X = c + t·d, whose image p(X) = p(d); a shape it hits has X in its box (the box holds every
 * point at which the shape's kernel reports a hit: {@code raytracer.kernel.ShapeBounds}), so the
 * shape is binned in the cell of p(d). A shadow ray from a point towards the centre reaches, within the slab
 * of k where shapes are, only points whose images lie on the segment between the images of its two
 * ends there; the cells around that segment hold every shape it can hit. Each cell lists its shapes
 * by a lower bound of their distance from the centre, so a nearest search stops once that bound
 * passes its best distance (ties included), and an any-hit search once it passes the far end of the
 * segment. The engine's nearest search ({@code raytracer.engine.Shapes}) keeps a tie rule that does
 * not depend on the order of the candidates, so it finds what its tree finds, to the bit.
 */
public final class RadialBins {

    /** Shapes whose image or whose place near the centre keeps them out of the cells, at most. */
    private static final int MAX_EVERYWHERE = 64;
    /** Entries (shape–cell pairs) at most: beyond this the tree is searched. */
    private static final long MAX_ENTRIES = 1L << 23;
    /** Relative margin of the images, far above their rounding (about 10⁻¹⁵). */
    private static final double MARGIN = 1e-7;
    /** A row's span of columns, packed into an int (at most 1024 columns). */
    private static final int SPAN_SHIFT = 16, SPAN_MASK = (1 << SPAN_SHIFT) - 1;
    /** A shadow ray that would look in more cells than this is searched in the tree. */
    private static final int MAX_QUERY_CELLS = 16;

    private final float cx, cy, cz;
    private final int k, a, b;
    /** σ: +1 when the shapes lie on the side of larger k, −1 on the smaller. */
    private final double side;
    /** The slab of σ(X − c)<sub>k</sub> over the binned shapes. */
    private final double nearK, farK;
    private final double u0, v0, su, sv;
    /** The margin of the grid's largest coordinate, by which a query's cells are widened too. */
    private final double reach;
    private final int nu, nv;
    /** Cell i's entries are entries[start[i] .. start[i+1]). */
    private final int[] start;
    private final int[] entries;
    /** Per entry, a lower bound of its shape's distance from the centre; ascending within a cell. */
    private final float[] lowerBounds;
    /** Shapes tested by every query, with their lower bounds. */
    private final int[] everywhere;

    private RadialBins(final float cx, final float cy, final float cz, final int k, final double side,
            final double nearK, final double farK, final double u0, final double v0, final double su,
            final double sv, final double reach, final int nu, final int nv, final int[] start, final int[] entries,
            final float[] lowerBounds, final int[] everywhere) {
        this.cx = cx;
        this.cy = cy;
        this.cz = cz;
        this.k = k;
        this.a = k == 0 ? 1 : 0;
        this.b = k == 2 ? 1 : 2;
        this.side = side;
        this.nearK = nearK;
        this.farK = farK;
        this.u0 = u0;
        this.v0 = v0;
        this.su = su;
        this.sv = sv;
        this.reach = reach;
        this.nu = nu;
        this.nv = nv;
        this.start = start;
        this.entries = entries;
        this.lowerBounds = lowerBounds;
        this.everywhere = everywhere;
    }

    /**
     * Bins the items (numbers the caller gives its shapes: the engine's leaf entries) whose boxes are
     * {@code boxes[6i .. 6i+5]} around the centre; null where that does not pay or cannot be done
     * (no items, too many shapes around the centre, too many entries). A triangle item's vertices are
     * {@code corners[9i .. 9i+8]} (NaN for the other items): it is listed only in the cells its image
     * meets, not in every cell of its image's box.
     */
    public static RadialBins build(final float cx, final float cy, final float cz, final int[] items, final float[] boxes,
            final float[] corners) {
        final int n = items.length;
        if (n == 0)
            return null;
        final double[] c = { cx, cy, cz };
        // The axis and side with the most boxes wholly beyond the centre; of equal counts, the widest gap.
        int bestK = -1, bestCount = -1;
        double bestSide = 1, bestGap = Double.NEGATIVE_INFINITY;
        for (int axis = 0; axis < 3; axis++)
            for (final double s : new double[] { 1, -1 }) {
                int count = 0;
                double gap = Double.POSITIVE_INFINITY;
                for (int i = 0; i < n; i++) {
                    final double near = near(boxes, i, axis, s, c);
                    if (near > 0) {
                        count++;
                        gap = Math.min(gap, near);
                    }
                }
                if (count > bestCount || count == bestCount && gap > bestGap) {
                    bestK = axis;
                    bestSide = s;
                    bestCount = count;
                    bestGap = gap;
                }
            }
        if (n - bestCount > MAX_EVERYWHERE)
            return null;
        final int k = bestK, a = k == 0 ? 1 : 0, b = k == 2 ? 1 : 2;
        final double side = bestSide;
        // Each binned box's image (widened) and lower bound of distance; the rest go everywhere.
        final double[] image = new double[4 * n];
        final boolean[] binned = new boolean[n];
        final float[] lower = new float[n];
        final double[] edges = new double[9 * n];
        double uLo = Double.POSITIVE_INFINITY, uHi = Double.NEGATIVE_INFINITY, vLo = Double.POSITIVE_INFINITY,
                vHi = Double.NEGATIVE_INFINITY, nearK = Double.POSITIVE_INFINITY, farK = Double.NEGATIVE_INFINITY;
        int everywhereCount = 0;
        for (int i = 0; i < n; i++) {
            lower[i] = lowerBound(boxes, i, c);
            final double near = near(boxes, i, k, side, c);
            if (!(near > 0)) {
                everywhereCount++;
                continue;
            }
            binned[i] = true;
            final double far = near(boxes, i, k, -side, c) * -1;
            nearK = Math.min(nearK, near);
            farK = Math.max(farK, far);
            double iuLo = Double.POSITIVE_INFINITY, iuHi = Double.NEGATIVE_INFINITY, ivLo = Double.POSITIVE_INFINITY,
                    ivHi = Double.NEGATIVE_INFINITY;
            for (int corner = 0; corner < 8; corner++) {
                final double xk = boxes[6 * i + k + ((corner & 1) == 0 ? 0 : 3)] - c[k];
                final double xa = boxes[6 * i + a + ((corner & 2) == 0 ? 0 : 3)] - c[a];
                final double xb = boxes[6 * i + b + ((corner & 4) == 0 ? 0 : 3)] - c[b];
                final double u = xa / (side * xk), v = xb / (side * xk);
                iuLo = Math.min(iuLo, u);
                iuHi = Math.max(iuHi, u);
                ivLo = Math.min(ivLo, v);
                ivHi = Math.max(ivHi, v);
            }
            edges(corners, i, k, a, b, side, c, edges);
            image[4 * i] = iuLo - margin(iuLo);
            image[4 * i + 1] = iuHi + margin(iuHi);
            image[4 * i + 2] = ivLo - margin(ivLo);
            image[4 * i + 3] = ivHi + margin(ivHi);
            uLo = Math.min(uLo, image[4 * i]);
            uHi = Math.max(uHi, image[4 * i + 1]);
            vLo = Math.min(vLo, image[4 * i + 2]);
            vHi = Math.max(vHi, image[4 * i + 3]);
        }
        final int binnedCount = n - everywhereCount;
        if (binnedCount == 0 || !(uHi > uLo) || !(vHi > vLo) || !Double.isFinite(uHi - uLo)
                || !Double.isFinite(vHi - vLo))
            return null;
        // Placing a point in a cell, (u − u0)·su, rounds relative to the grid's largest coordinate,
        // not the point's: every image, strip and query is widened by the margin of that too.
        final double reach = margin(Math.max(Math.max(Math.abs(uLo), Math.abs(uHi)),
                Math.max(Math.abs(vLo), Math.abs(vHi))));
        for (int i = 0; i < n; i++)
            if (binned[i]) {
                image[4 * i] -= reach;
                image[4 * i + 1] += reach;
                image[4 * i + 2] -= reach;
                image[4 * i + 3] += reach;
            }
        uLo -= reach;
        uHi += reach;
        vLo -= reach;
        vHi += reach;
        // About sixteen cells per shape, as square as the image's box allows: fewer leave a shadow ray
        // more shapes to test, more cost memory and building time without a faster search
        // (docs/bench/README.md has the counts that chose it).
        final double aspect = (uHi - uLo) / (vHi - vLo);
        final double cells = 16.0 * binnedCount;
        final int nu = (int) Math.max(1, Math.min(1024, Math.round(Math.sqrt(cells * aspect))));
        final int nv = (int) Math.max(1, Math.min(1024, Math.round(Math.sqrt(cells / aspect))));
        final double su = nu / (uHi - uLo), sv = nv / (vHi - vLo);
        // Each binned item's rows, from its first, and in each row its span of columns: worked out
        // once, for the count of each cell's entries and then for filling them in.
        final double[] stripLo = new double[nv], stripHi = new double[nv];
        for (int j = 0; j < nv; j++) {
            final double top = vLo + j / sv, bottom = vLo + (j + 1) / sv;
            stripLo[j] = top - margin(top) - reach;
            stripHi[j] = bottom + margin(bottom) + reach;
        }
        final int[] firstRow = new int[n], spanAt = new int[n + 1];
        int rows = 0;
        for (int i = 0; i < n; i++) {
            spanAt[i] = rows;
            if (!binned[i])
                continue;
            firstRow[i] = cell(image[4 * i + 2], vLo, sv, nv);
            rows += cell(image[4 * i + 3], vLo, sv, nv) - firstRow[i] + 1;
        }
        spanAt[n] = rows;
        // A row of an item's box holds it in one cell at least, but for the thinnest of triangles.
        if (rows > MAX_ENTRIES)
            return null;
        final int[] spans = new int[rows];
        final int[] count = new int[nu * nv + 1];
        long total = 0;
        for (int i = 0; i < n; i++)
            for (int r = spanAt[i], j = firstRow[i]; r < spanAt[i + 1]; r++, j++) {
                final int span = span(image, edges, i, stripLo[j], stripHi[j], uLo, su, nu, reach);
                spans[r] = span;
                for (int u = span >> SPAN_SHIFT, last = span & SPAN_MASK; u <= last; u++)
                    count[j * nu + u + 1]++;
                total += Math.max(0, (span & SPAN_MASK) - (span >> SPAN_SHIFT) + 1);
                if (total > MAX_ENTRIES)
                    return null;
            }
        for (int cell = 0; cell < nu * nv; cell++)
            count[cell + 1] += count[cell];
        final int[] start = count.clone();
        // The binned shapes by lower bound (a non-negative float's bits order as the float does),
        // then counted into their cells in that order: each cell's list comes out ascending.
        final long[] byBound = new long[binnedCount];
        for (int i = 0, j = 0; i < n; i++)
            if (binned[i])
                byBound[j++] = (long) Float.floatToRawIntBits(lower[i]) << 32 | i;
        Arrays.sort(byBound);
        final int[] entries = new int[(int) total];
        final float[] lowerBounds = new float[(int) total];
        final int[] fill = Arrays.copyOf(count, nu * nv);
        for (final long key : byBound) {
            final int i = (int) key;
            for (int r = spanAt[i], j = firstRow[i]; r < spanAt[i + 1]; r++, j++)
                for (int u = spans[r] >> SPAN_SHIFT, last = spans[r] & SPAN_MASK; u <= last; u++) {
                    final int e = fill[j * nu + u]++;
                    entries[e] = items[i];
                    lowerBounds[e] = lower[i];
                }
        }
        final int[] everywhere = new int[everywhereCount];
        for (int i = 0, e = 0; i < n; i++)
            if (!binned[i])
                everywhere[e++] = items[i];
        final double slack = margin(farK);
        return new RadialBins(cx, cy, cz, k, side, nearK - slack, farK + slack, uLo, vLo, su, sv, reach, nu, nv,
                start, entries, lowerBounds, everywhere);
    }

    /**
     * The three edge lines of a triangle item's image, as coefficients (A, B, C) of A·u + B·v + C,
     * non-negative inside, into edges[9i .. 9i+8]; NaN where the item is no triangle or its image
     * is too thin for its edges to say more than its box. The triangle lies beyond the centre, where
     * the projection maps it onto the triangle of its vertices' images.
     */
    private static void edges(final float[] corners, final int i, final int k, final int a, final int b,
            final double side, final double[] c, final double[] edges) {
        edges[9 * i] = Double.NaN;
        if (Float.isNaN(corners[9 * i]))
            return;
        final int p = 9 * i;
        final double k0 = side * (corners[p + k] - c[k]), k1 = side * (corners[p + 3 + k] - c[k]),
                k2 = side * (corners[p + 6 + k] - c[k]);
        final double u0 = (corners[p + a] - c[a]) / k0, v0 = (corners[p + b] - c[b]) / k0;
        final double u1 = (corners[p + 3 + a] - c[a]) / k1, v1 = (corners[p + 3 + b] - c[b]) / k1;
        final double u2 = (corners[p + 6 + a] - c[a]) / k2, v2 = (corners[p + 6 + b] - c[b]) / k2;
        final double area = (u1 - u0) * (v2 - v0) - (v1 - v0) * (u2 - u0);
        final double extent = Math.max(Math.max(Math.abs(u1 - u0), Math.abs(u2 - u0)),
                Math.max(Math.abs(v1 - v0), Math.abs(v2 - v0)));
        if (!(Math.abs(area) > 1e-6 * extent * extent))
            return;
        final double orientation = Math.signum(area);
        edge(edges, p, u0, v0, u1, v1, orientation);
        edge(edges, p + 3, u1, v1, u2, v2, orientation);
        edge(edges, p + 6, u2, v2, u0, v0, orientation);
    }

    /** The line through (u, v) and (nextU, nextV), non-negative on the triangle's side, into edges[at .. at+2]. */
    private static void edge(final double[] edges, final int at, final double u, final double v, final double nextU,
            final double nextV, final double orientation) {
        final double ea = -(nextV - v) * orientation, eb = (nextU - u) * orientation;
        edges[at] = ea;
        edges[at + 1] = eb;
        edges[at + 2] = -(ea * u + eb * v);
    }

    /**
     * The columns of a row that item i is listed in, as first &lt;&lt; SPAN_SHIFT | last (first &gt;
     * last: none): those of its image's box, and of a triangle only those whose cells, widened by
     * the margin, its image meets. Within the row's strip of v (widened: stripLo … stripHi), each edge line A·u + B·v + C
     * ≥ 0 bounds u from one side by its value at the strip's end that favours it; the bounds are
     * rounded outwards far beyond the rounding of their computation, so no cell the image meets is
     * left out.
     */
    private static int span(final double[] image, final double[] edges, final int i, final double stripLo,
            final double stripHi, final double u0, final double su, final int nu, final double reach) {
        int first = cell(image[4 * i], u0, su, nu), last = cell(image[4 * i + 1], u0, su, nu);
        if (!Double.isNaN(edges[9 * i])) {
            double lo = Double.NEGATIVE_INFINITY, hi = Double.POSITIVE_INFINITY;
            for (int e = 9 * i; e < 9 * i + 9; e += 3) {
                final double ea = edges[e], eb = edges[e + 1], ec = edges[e + 2];
                final double bv = eb * (eb > 0 ? stripHi : stripLo);
                final double rest = bv + ec, slack = 1e-9 * (Math.abs(bv) + Math.abs(ec));
                if (ea > 0)
                    lo = Math.max(lo, -(rest + slack) / ea);
                else if (ea < 0)
                    hi = Math.min(hi, -(rest + slack) / ea);
                else if (rest + slack < 0)
                    return 1 << SPAN_SHIFT;
            }
            if (lo > Double.NEGATIVE_INFINITY) {
                lo -= 2 * margin(lo) + 1e-9 * Math.abs(lo) + reach;
                first = Math.max(first, cell(lo, u0, su, nu));
            }
            if (hi < Double.POSITIVE_INFINITY) {
                hi += 2 * margin(hi) + 1e-9 * Math.abs(hi) + reach;
                last = Math.min(last, cell(hi, u0, su, nu));
            }
        }
        return first << SPAN_SHIFT | last;
    }

    /** σ·(the box's nearest k-coordinate on side σ − c): positive when the box lies wholly beyond c. */
    private static double near(final float[] boxes, final int i, final int axis, final double side, final double[] c) {
        return side > 0 ? boxes[6 * i + axis] - c[axis] : c[axis] - boxes[6 * i + 3 + axis];
    }

    /** A lower bound of the distance from c to the box, rounded down. */
    private static float lowerBound(final float[] boxes, final int i, final double[] c) {
        double sum = 0;
        for (int axis = 0; axis < 3; axis++) {
            final double g = Math.max(0, Math.max(boxes[6 * i + axis] - c[axis], c[axis] - boxes[6 * i + 3 + axis]));
            sum += g * g;
        }
        // A ray's distance t is |X − c| / |d|, and a float unit vector's length is 1 within 2⁻²².
        return Math.max(0, Math.nextDown((float) (Math.sqrt(sum) * (1 - 1e-6))));
    }

    private static double margin(final double x) {
        return MARGIN * (1 + Math.abs(x));
    }

    private static int cell(final double x, final double lo, final double scale, final int n) {
        final double f = (x - lo) * scale;
        return f <= 0 ? 0 : f >= n ? n - 1 : (int) f;
    }

    /** The items tested by every query. */
    public int[] everywhere() {
        return everywhere;
    }

    /** Entries of cell i: {@link #entry}(e) for e in [{@link #cellStart}(i), cellStart(i + 1)). */
    public int cellStart(final int cell) {
        return start[cell];
    }

    public int entry(final int e) {
        return entries[e];
    }

    public float lowerBound(final int e) {
        return lowerBounds[e];
    }

    /** Whether the ray starts at the centre, to the bit (a camera ray). */
    public boolean startsAtCentre(final float ox, final float oy, final float oz) {
        return ox == cx && oy == cy && oz == cz && Float.floatToRawIntBits(ox) == Float.floatToRawIntBits(cx)
                && Float.floatToRawIntBits(oy) == Float.floatToRawIntBits(cy)
                && Float.floatToRawIntBits(oz) == Float.floatToRawIntBits(cz);
    }

    /**
     * The cell of a ray from the centre with direction d; −1 when no binned shape can lie that way
     * (the ray leaves the side of the shapes, or points beyond their images).
     */
    public int cellOf(final float dx, final float dy, final float dz) {
        final double dk = side * pick(dx, dy, dz, k);
        if (!(dk > 0))
            return -1;
        final double inv = 1 / dk;
        final double u = pick(dx, dy, dz, a) * inv, v = pick(dx, dy, dz, b) * inv;
        final double fu = (u - u0) * su, fv = (v - v0) * sv;
        if (!(fu >= 0 && fu < nu && fv >= 0 && fv < nv))
            return -1;
        return (int) fv * nu + (int) fu;
    }

    /**
     * For a ray from o with direction d towards the centre, searched up to tmax: the cells its part
     * within the shapes' slab may meet, as {first column, last column, first row, last row} into
     * range, and the largest distance from the centre of that part; NaN where the cells are too many
     * or the ray does not run towards the centre's side, so the tree must be searched; −1 where the
     * ray cannot reach any binned shape.
     */
    public double cellsTowards(final float ox, final float oy, final float oz, final float dx, final float dy, final float dz,
            final float tmax, final int[] range) {
        final double ok = side * (pick(ox, oy, oz, k) - pick(cx, cy, cz, k)), dk = side * pick(dx, dy, dz, k);
        if (!(dk < 0) || !(tmax >= 0))
            return Double.NaN;
        // σ(X − c)_k = ok + t·dk falls along the ray; the part with it in [nearK, farK]:
        final double inv = 1 / dk;
        final double t0 = Math.max(0, (farK - ok) * inv), t1 = Math.min(tmax, (nearK - ok) * inv);
        if (!(t0 <= t1))
            return -1;
        final double oa = pick(ox, oy, oz, a) - pick(cx, cy, cz, a), ob = pick(ox, oy, oz, b) - pick(cx, cy, cz, b);
        final double da = pick(dx, dy, dz, a), db = pick(dx, dy, dz, b);
        final double k0 = ok + t0 * dk, k1 = ok + t1 * dk;
        if (!(k0 > 0 && k1 > 0))
            return Double.NaN;
        final double a0 = oa + t0 * da, b0 = ob + t0 * db, a1 = oa + t1 * da, b1 = ob + t1 * db;
        final double inv0 = 1 / k0, inv1 = 1 / k1;
        final double ua = a0 * inv0, va = b0 * inv0, ub = a1 * inv1, vb = b1 * inv1;
        final double uLo = Math.min(ua, ub), uHi = Math.max(ua, ub), vLo = Math.min(va, vb), vHi = Math.max(va, vb);
        final double fu0 = (uLo - margin(uLo) - reach - u0) * su, fu1 = (uHi + margin(uHi) + reach - u0) * su;
        final double fv0 = (vLo - margin(vLo) - reach - v0) * sv, fv1 = (vHi + margin(vHi) + reach - v0) * sv;
        if (fu1 < 0 || fu0 >= nu || fv1 < 0 || fv0 >= nv)
            return -1;
        final int i0 = (int) Math.max(0, fu0), i1 = (int) Math.min(nu - 1, fu1);
        final int j0 = (int) Math.max(0, fv0), j1 = (int) Math.min(nv - 1, fv1);
        if ((long) (i1 - i0 + 1) * (j1 - j0 + 1) > MAX_QUERY_CELLS)
            return Double.NaN;
        range[0] = i0;
        range[1] = i1;
        range[2] = j0;
        range[3] = j1;
        // The distance from c is convex along the ray, so the part's largest is at one of its ends.
        return Math.sqrt(Math.max(k0 * k0 + a0 * a0 + b0 * b0, k1 * k1 + a1 * a1 + b1 * b1)) * (1 + 1e-6);
    }

    /** The cells of the grid. */
    public int cells() {
        return nu * nv;
    }

    /** Shape–cell pairs listed. */
    public int entryCount() {
        return entries.length;
    }

    /** Bytes held by the arrays (object headers aside). */
    public long bytes() {
        return 4L * (start.length + entries.length + lowerBounds.length + everywhere.length);
    }

    /** Columns of the grid (cell = row · columns + column). */
    public int columns() {
        return nu;
    }

    private static double pick(final float x, final float y, final float z, final int axis) {
        return axis == 0 ? x : axis == 1 ? y : z;
    }
}
