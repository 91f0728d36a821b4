package raytracer.engine;

import java.util.Arrays;

/**
 * Shading as a table: each material is a colour, a checkerboard of two materials, a Phong material
 * over an inner one, an image texture, a choice of materials by the triangle hit (a mesh's faces'
 * materials), or foreign (a shader the engine does not know; samples that reach one are shaded by
 * their own code instead). Materials are added children first, so a material's number is
 * larger than its children's; a material that contains a foreign one anywhere counts as foreign.
 * Filled before rendering, read only while rendering.
 */
public final class Materials {

    static final int COLOR = 0, CHECKER = 1, PHONG = 2, FOREIGN = 3, TEXTURE = 4, BY_TRIANGLE = 5;
    /**
     * Floats per material: a colour's r, g, b; a checkerboard's scale; Phong's ambient r, g, b, kd, ks,
     * shininess; a texture's tint r, g, b.
     */
    private static final int FLOATS = 6;

    private int[] kind = new int[8];
    /** A checkerboard's two materials; Phong's inner material in the first; a texture's width and height. */
    private int[] first = new int[8], second = new int[8];
    private float[] params = new float[FLOATS * 8];
    /** A texture's texels (0xRRGGBB, rows from the top); the materials of a choice by triangle, by its number. */
    private int[][] table = new int[8][];
    private boolean[] foreign = new boolean[8];
    private int count;

    private int add(final int k, final int a, final int b, final boolean isForeign, final float... p) {
        if (count == kind.length) {
            kind = Arrays.copyOf(kind, 2 * count);
            first = Arrays.copyOf(first, 2 * count);
            second = Arrays.copyOf(second, 2 * count);
            params = Arrays.copyOf(params, 2 * params.length);
            table = Arrays.copyOf(table, 2 * count);
            foreign = Arrays.copyOf(foreign, 2 * count);
        }
        kind[count] = k;
        first[count] = a;
        second[count] = b;
        foreign[count] = isForeign;
        System.arraycopy(p, 0, params, FLOATS * count, p.length);
        return count++;
    }

    private void require(final int material) {
        if (material < 0 || material >= count)
            throw new IllegalArgumentException("material " + material + " is not one of the " + count + " defined");
    }

    /** One colour everywhere (channels in [0, 1]). */
    public int color(final float r, final float g, final float b) {
        return add(COLOR, -1, -1, false, r, g, b);
    }

    /** Material a where ⌊u/scale⌋ + ⌊v/scale⌋ is even, b where it is odd. */
    public int checkerBoard(final int a, final int b, final float scale) {
        require(a);
        require(b);
        return add(CHECKER, a, b, foreign[a] || foreign[b], scale);
    }

    /** Phong shading of the inner material's colour under the scene's point lights (see {@link SampleTracer}). */
    public int phong(final int inner, final float ambientR, final float ambientG, final float ambientB,
            final float diffuse, final float specular, final float shininess) {
        require(inner);
        return add(PHONG, inner, -1, foreign[inner], ambientR, ambientG, ambientB, diffuse, specular, shininess);
    }

    /**
     * The colour of an image at the hit's texture coordinates times a tint, as
     * {@code ShadingKernel.texture} computes it; texels 0xRRGGBB row by row from the top, not copied.
     */
    public int texture(final int[] texels, final int width, final int height, final float tintR, final float tintG,
            final float tintB) {
        if (width <= 0 || height <= 0 || (long) width * height != texels.length)
            throw new IllegalArgumentException("a " + width + "x" + height + " texture needs as many texels, got "
                    + texels.length);
        final int m = add(TEXTURE, width, height, false, tintR, tintG, tintB);
        table[m] = texels;
        return m;
    }

    /** Material ofTriangle[p] for a hit on triangle number p of its mesh (its part); copied. */
    public int byTriangle(final int[] ofTriangle) {
        boolean anyForeign = false;
        for (final int m : ofTriangle) {
            require(m);
            anyForeign |= foreign[m];
        }
        final int m = add(BY_TRIANGLE, -1, -1, anyForeign);
        table[m] = ofTriangle.clone();
        return m;
    }

    /** A material the engine cannot evaluate. */
    public int foreign() {
        return add(FOREIGN, -1, -1, true);
    }

    public int count() {
        return count;
    }

    boolean isForeign(final int material) {
        return foreign[material];
    }

    int kind(final int material) {
        return kind[material];
    }

    int first(final int material) {
        return first[material];
    }

    int second(final int material) {
        return second[material];
    }

    int[] table(final int material) {
        return table[material];
    }

    float param(final int material, final int i) {
        return params[FLOATS * material + i];
    }
}
