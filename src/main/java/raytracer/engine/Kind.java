package raytracer.engine;

import raytracer.kernel.ShapeBounds;
import raytracer.kernel.SurfaceKernel;

/**
 * The kinds of shape the engine holds, a closed set. Each kind says here how many floats it is
 * stored in, its box and its hit's surface, and the search's test of a candidate ({@link Shapes})
 * is a switch over the kinds without a default: a new kind does not compile until each of these
 * handles it. What remains is its {@code GeometrySink} method, through which the course's classes
 * describe it, and, where its box alone would bin it too widely, how the bins list it (a
 * triangle's image). Planes are unbounded: the search tests them apart, first, and the tree and
 * the bins never hold one.
 */
public enum Kind {

    /** Vertices a, b, c: 9 floats. A hit's surface parameters are its weights of b and c. */
    TRIANGLE(9, true, false) {
        @Override
        void box(final float[] data, final int at, final float[] box, final int to) {
            ShapeBounds.triangle(data, at, box, to);
        }

        @Override
        void corners(final float[] data, final int at, final float[] corners, final int to) {
            System.arraycopy(data, at, corners, to, 9);
        }

        @Override
        void surface(final Shapes shapes, final Query q, final float[] scratch, final float[] surface) {
            final float[] v = shapes.data(this);
            final int k = 9 * q.index;
            SurfaceKernel.trianglePoint(v, k, k + 3, k + 6, q.u, q.v, surface);
            SurfaceKernel.triangleNormal(v, k, k + 3, k + 6, surface);
        }

        @Override
        void uv(final Shapes shapes, final Query q, final float[] scratch, final float[] surface) {
            surface[SurfaceKernel.UV] = q.u;
            surface[SurfaceKernel.UV + 1] = q.v;
        }
    },

    /** Centre and radius: 4 floats. */
    SPHERE(4, true, true) {
        @Override
        void box(final float[] data, final int at, final float[] box, final int to) {
            ShapeBounds.sphere(data[at], data[at + 1], data[at + 2], data[at + 3], box, to);
        }

        @Override
        void surface(final Shapes shapes, final Query q, final float[] scratch, final float[] surface) {
            final float[] c = shapes.data(this);
            final int k = 4 * q.index;
            SurfaceKernel.sphere(q.ox(), q.oy(), q.oz(), q.dx(), q.dy(), q.dz(), q.t, c[k], c[k + 1], c[k + 2], c[k + 3],
                    surface);
        }

        @Override
        void uv(final Shapes shapes, final Query q, final float[] scratch, final float[] surface) {
            SurfaceKernel.sphereUV(surface[SurfaceKernel.NORMAL], surface[SurfaceKernel.NORMAL + 1],
                    surface[SurfaceKernel.NORMAL + 2], surface);
        }
    },

    /** Support point and unit normal: 6 floats. */
    PLANE(6, false, false) {
        @Override
        void box(final float[] data, final int at, final float[] box, final int to) {
            for (int axis = 0; axis < 3; axis++) {
                box[to + axis] = Float.NEGATIVE_INFINITY;
                box[to + 3 + axis] = Float.POSITIVE_INFINITY;
            }
        }

        @Override
        void surface(final Shapes shapes, final Query q, final float[] scratch, final float[] surface) {
            final float[] p = shapes.data(this);
            final int k = 6 * q.index;
            local(q, p, k, scratch);
            SurfaceKernel.planePoint(scratch[0], scratch[1], scratch[2], p[k], p[k + 1], p[k + 2], p[k + 3], p[k + 4],
                    p[k + 5], surface);
            surface[SurfaceKernel.NORMAL] = p[k + 3];
            surface[SurfaceKernel.NORMAL + 1] = p[k + 4];
            surface[SurfaceKernel.NORMAL + 2] = p[k + 5];
        }

        @Override
        void uv(final Shapes shapes, final Query q, final float[] scratch, final float[] surface) {
            final int k = 6 * q.index;
            local(q, shapes.data(this), k, scratch);
            final float[] a = shapes.planeAxes();
            SurfaceKernel.planeUV(scratch[0], scratch[1], scratch[2], 0f, 0f, 0f, a[k], a[k + 1], a[k + 2], a[k + 3],
                    a[k + 4], a[k + 5], surface);
        }

        /** The query's hit point relative to the support point of the plane at p[k], into local[0..2]. */
        private void local(final Query q, final float[] p, final int k, final float[] local) {
            SurfaceKernel.planeLocal(q.ox(), q.oy(), q.oz(), q.dx(), q.dy(), q.dz(), q.t, p[k], p[k + 1], p[k + 2], local,
                    0);
        }
    };

    /** Floats per shape of this kind. */
    final int floats;
    /** Whether shapes of this kind have a finite box, and so go into the tree and the bins. */
    final boolean bounded;
    /** Whether {@link #uv} reads the hit's normal, which {@link #surface} puts into the surface array. */
    final boolean uvFromNormal;

    Kind(final int floats, final boolean bounded, final boolean uvFromNormal) {
        this.floats = floats;
        this.bounded = bounded;
        this.uvFromNormal = uvFromNormal;
    }

    /**
     * The box of the shape at data[at..] (see {@link ShapeBounds}), into box[to..to+5]; a plane's is
     * everything.
     */
    abstract void box(float[] data, int at, float[] box, int to);

    /**
     * What {@link raytracer.accel.RadialBins} bins the shape at data[at..] by besides its box, into
     * corners[to..to+8]: a triangle's vertices, whose image it is listed by. Any other kind is binned
     * by its box alone, which always holds it: NaN in corners[to].
     */
    void corners(final float[] data, final int at, final float[] corners, final int to) {
        corners[to] = Float.NaN;
    }

    /**
     * The point, error bound and normal of the hit the query found on a shape of this kind, into
     * surface ({@link SurfaceKernel}'s layout); scratch holds at least 3 floats.
     */
    abstract void surface(Shapes shapes, Query q, float[] scratch, float[] surface);

    /**
     * The texture coordinates of that hit, into surface; surface must hold the hit's normal already
     * where {@link #uvFromNormal}.
     */
    abstract void uv(Shapes shapes, Query q, float[] scratch, float[] surface);
}
