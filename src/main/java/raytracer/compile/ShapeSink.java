package raytracer.compile;

import raytracer.engine.ShapesBuilder;
import raytracer.geom.GeometrySink;

/** Passes the shapes a course primitive describes to the engine's builder. */
final class ShapeSink implements GeometrySink {

    private final ShapesBuilder shapes;

    ShapeSink(final ShapesBuilder shapes) {
        this.shapes = shapes;
    }

    @Override
    public void triangle(final float ax, final float ay, final float az, final float bx, final float by, final float bz,
            final float cx, final float cy, final float cz) {
        shapes.triangle(ax, ay, az, bx, by, bz, cx, cy, cz);
    }

    @Override
    public void sphere(final float cx, final float cy, final float cz, final float r) {
        shapes.sphere(cx, cy, cz, r);
    }

    @Override
    public void plane(final float sx, final float sy, final float sz, final float nx, final float ny, final float nz) {
        shapes.plane(sx, sy, sz, nx, ny, nz);
    }
}
