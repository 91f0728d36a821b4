package raytracer.course;

import java.io.FileNotFoundException;
import java.util.List;

import raytracer.core.LightSource;
import raytracer.core.OBJReader;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Scene;
import raytracer.core.Shader;
import raytracer.core.def.Accelerator;
import raytracer.core.def.BVH;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;
import raytracer.shade.ShaderFactory;
import raytracer.shade.SingleColor;

/**
 * The course Main's scene. It lives outside the course's packages and uses nothing but the course's
 * API, so that it builds the same scene whichever copy of the framework the class path holds (a
 * student's project may bring its own {@code Main}, which has no such method).
 */
public final class MainScene {

    private MainScene() {
    }

    /** Puts the model into the scene: the course's Main reads it with OBJReader into a BVH. */
    @FunctionalInterface
    public interface Model {
        /**
         * Adds the model, shaded by shader, scaled by scale and then moved by translate, to the scene's
         * accelerator.
         */
        void addTo(Accelerator scene, Shader shader, float scale, Vec3 translate) throws FileNotFoundException;
    }

    /** The course's model scale: the bunny is 25 times its file's size in the scene. */
    public static final float MODEL_SCALE = 25;
    /** The course's model translation, after the scale. */
    public static final Vec3 MODEL_TRANSLATE = new Vec3(-3, 0, 0);

    /**
     * The course's scene, built exactly as the course's Main builds it, with whatever classes the
     * class path holds (a student's impl folder, if it is there): the triangle, the checkerboard floor
     * and the two Phong spheres in a SimpleAccelerator, the model read by {@code OBJReader} with scale
     * 25 and translation (−3, 0, 0) into a {@code BVH}, {@code buildBVH()}, one white point light. The
     * camera is the course's, its height 4·height/width so that other image sizes keep its width.
     */
    public static Scene build(final String modelFile, final int width, final int height)
            throws FileNotFoundException {
        return build(width, height, Vec3.ZERO, (scene, shader, scale, translate) -> {
            final BVH bvh = new BVH();
            OBJReader.read(modelFile, bvh, shader, scale, translate);
            bvh.buildBVH();
            scene.add(bvh);
        });
    }

    /**
     * The course's scene moved by offset (every point of it, the model's translation too), its model
     * put in by model: the one place the scene is written.
     */
    public static Scene build(final int width, final int height, final Vec3 offset, final Model model)
            throws FileNotFoundException {
        final LightSource light = new PointLightSource(at(-10, 10, -10, offset), Color.WHITE);
        final Color ambient = Color.WHITE.scale(0.05f);
        final Accelerator accel = new SimpleAccelerator();
        accel.add(new StandardObj(GeomFactory.createTriangle(at(-3, .5f, -1.5f, offset), at(-1, 2.5f, -1.5f, offset),
                at(1, .5f, -1.5f, offset)), new SingleColor(Color.YELLOW)));
        accel.add(new StandardObj(GeomFactory.createPlane(Vec3.Y, at(0, 0, 0, offset)), ShaderFactory
                .createCheckerBoard(new SingleColor(Color.BLACK), new SingleColor(Color.WHITE), 2f)));
        accel.add(new StandardObj(GeomFactory.createSphere(at(0, 1, 0, offset), 1),
                ShaderFactory.createPhong(new SingleColor(Color.BLUE), ambient, 0.4f, 1.0f, 15)));
        accel.add(new StandardObj(GeomFactory.createSphere(at(1, 1.3f, 0, offset), 1),
                ShaderFactory.createPhong(new SingleColor(Color.RED), ambient, 0.4f, 1.0f, 15)));
        model.addTo(accel, modelShader(), MODEL_SCALE, MODEL_TRANSLATE.add(offset));
        return new StandardScene(new PerspectiveCamera(at(0, 4, -10, offset), at(0, 0, 0, offset), new Vec3(0, 5, 0),
                3, 4, 4f * height / width), List.of(light), accel);
    }

    /** The course's shader of the model: green Phong, as the course's Main shades the bunny. */
    public static Shader modelShader() {
        return ShaderFactory.createPhong(new SingleColor(Color.GREEN), Color.WHITE.scale(0.05f), 1.f, .5f, 50);
    }

    private static Point at(final float x, final float y, final float z, final Vec3 offset) {
        return new Point(x, y, z).add(offset);
    }
}
