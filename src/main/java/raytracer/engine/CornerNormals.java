package raytracer.engine;

/**
 * A smooth-shaded source's normals: normal k at {@code normals[3k]}, corner c of part p using
 * normal {@code corners[3p + c]}; a part with a corner of −1 is shaded flat. Read only.
 */
public final class CornerNormals {

    final float[] normals;
    final int[] corners;

    public CornerNormals(final float[] normals, final int[] corners) {
        if (normals.length % 3 != 0 || corners.length % 3 != 0)
            throw new IllegalArgumentException("normals and corners come in triples, got " + normals.length + " and "
                    + corners.length);
        this.normals = normals;
        this.corners = corners;
    }

    boolean smooth(final int part) {
        return corners[3 * part] >= 0 && corners[3 * part + 1] >= 0 && corners[3 * part + 2] >= 0;
    }
}
