package raytracer.geom;

/** Receives the shapes a {@link FlatPrimitive} consists of. */
public interface GeometrySink {

    /** A triangle with vertices a, b, c. */
    void triangle(float ax, float ay, float az, float bx, float by, float bz, float cx, float cy, float cz);

    /** A sphere with centre c and radius r. */
    void sphere(float cx, float cy, float cz, float r);

    /** A plane through s with unit normal n. */
    void plane(float sx, float sy, float sz, float nx, float ny, float nz);
}
