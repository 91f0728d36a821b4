package raytracer.engine;

import java.util.ArrayList;
import java.util.List;

import raytracer.accel.RadialBins;

/**
 * Everything a sample needs, as numbers: the shapes, each source's material, point lights, the
 * camera and the background. Immutable; each render thread traces it with a {@link SampleTracer}
 * of its own.
 */
public final class EngineScene {

    final Shapes shapes;
    final Materials materials;
    /** The material of each source of the shapes. */
    final int[] sourceMaterial;
    /** Whether a source is seen from both sides: its normal turned to face the ray (see {@link SampleTracer}). */
    final boolean[] twoSided;
    /** A smooth-shaded source's corner normals; null for flat shading. */
    final CornerNormals[] normals;
    /** A textured source's corner texture coordinates; null where the barycentric ones serve. */
    final CornerTextures[] textures;
    /** Per light: position x, y, z, colour r, g, b. */
    final float[] lights;
    final PinholeCamera camera;
    final float backgroundR, backgroundG, backgroundB;
    /** The shapes binned around the camera's pinhole, for camera rays; null where that does not serve. */
    final RadialBins cameraBins;
    /** Per light, the shapes binned around it, for shadow rays; an entry is null where that does not serve. */
    final RadialBins[] lightBins;

    /**
     * @param sourceMaterial the material of each source of the shapes
     * @param twoSided       whether each source is seen from both sides
     * @param normals        each source's corner normals, null where it is shaded flat
     * @param textures       each source's corner texture coordinates, null where it has none
     * @param lights         per point light: position x, y, z, colour r, g, b
     * @param camera         the camera, or null when rays come from elsewhere
     * @param background     the colour of rays that hit nothing (r, g, b)
     */
    public EngineScene(final Shapes shapes, final Materials materials, final int[] sourceMaterial,
            final boolean[] twoSided, final CornerNormals[] normals, final CornerTextures[] textures,
            final float[] lights, final PinholeCamera camera, final float[] background) {
        final int n = shapes.sourceCount();
        if (sourceMaterial.length != n || twoSided.length != n || normals.length != n || textures.length != n)
            throw new IllegalArgumentException(n + " sources need as many materials, sides, normals and textures, got "
                    + sourceMaterial.length + ", " + twoSided.length + ", " + normals.length + " and " + textures.length);
        for (final int m : sourceMaterial)
            if (m < 0 || m >= materials.count())
                throw new IllegalArgumentException("material " + m + " is not one of the " + materials.count() + " defined");
        if (lights.length % 6 != 0)
            throw new IllegalArgumentException("lights need 6 numbers each, got " + lights.length);
        this.shapes = shapes;
        this.materials = materials;
        this.sourceMaterial = sourceMaterial.clone();
        this.twoSided = twoSided.clone();
        this.normals = normals.clone();
        this.textures = textures.clone();
        this.lights = lights.clone();
        this.camera = camera;
        this.backgroundR = background[0];
        this.backgroundG = background[1];
        this.backgroundB = background[2];
        cameraBins = camera == null ? null : shapes.binsAround(camera.px, camera.py, camera.pz);
        lightBins = new RadialBins[lights.length / 6];
        for (int i = 0; i < lightBins.length; i++)
            lightBins[i] = shapes.binsAround(lights[6 * i], lights[6 * i + 1], lights[6 * i + 2]);
    }

    public Shapes shapes() {
        return shapes;
    }

    /** The size of one point's bins: around the camera, or light i (1, 2, ...). */
    public record BinsSize(String around, int cells, int entries, long bytes) {
    }

    /** The bins this scene has, the camera's first; none where the tree serves alone. */
    public List<BinsSize> bins() {
        final List<BinsSize> sizes = new ArrayList<>();
        if (cameraBins != null)
            sizes.add(new BinsSize("the camera", cameraBins.cells(), cameraBins.entryCount(), cameraBins.bytes()));
        for (int i = 0; i < lightBins.length; i++)
            if (lightBins[i] != null)
                sizes.add(new BinsSize("light " + (i + 1), lightBins[i].cells(), lightBins[i].entryCount(),
                        lightBins[i].bytes()));
        return sizes;
    }

    /** Whether rays can be cast here, or must be given to {@link SampleTracer#trace}. */
    public boolean hasCamera() {
        return camera != null;
    }

    /** A tracer for one thread. */
    public SampleTracer tracer() {
        return new SampleTracer(this);
    }
}
