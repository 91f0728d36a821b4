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

    /**
     * The course's scene, built exactly as the course's Main builds it, with whatever classes the
     * class path holds (a student's impl folder, if it is there): the triangle, the checkerboard floor
     * and the two Phong spheres in a SimpleAccelerator, the model read by {@code OBJReader} with scale
     * 25 and translation (−3, 0, 0) into a {@code BVH}, {@code buildBVH()}, one white point light. The
     * camera is the course's, its height 4·height/width so that other image sizes keep its width.
     */
    public static Scene build(final String modelFile, final int width, final int height)
            throws FileNotFoundException {
        final LightSource light = new PointLightSource(new Point(-10, 10, -10), Color.WHITE);
        final Color ambient = Color.WHITE.scale(0.05f);
        final Accelerator accel = new SimpleAccelerator();
        accel.add(new StandardObj(GeomFactory.createTriangle(new Point(-3, .5f, -1.5f), new Point(-1, 2.5f, -1.5f),
                new Point(1, .5f, -1.5f)), new SingleColor(Color.YELLOW)));
        accel.add(new StandardObj(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN), ShaderFactory
                .createCheckerBoard(new SingleColor(Color.BLACK), new SingleColor(Color.WHITE), 2f)));
        accel.add(new StandardObj(GeomFactory.createSphere(new Point(0, 1, 0), 1),
                ShaderFactory.createPhong(new SingleColor(Color.BLUE), ambient, 0.4f, 1.0f, 15)));
        accel.add(new StandardObj(GeomFactory.createSphere(new Point(1, 1.3f, 0), 1),
                ShaderFactory.createPhong(new SingleColor(Color.RED), ambient, 0.4f, 1.0f, 15)));
        final BVH bvh = new BVH();
        final Shader green = ShaderFactory.createPhong(new SingleColor(Color.GREEN), ambient, 1.f, .5f, 50);
        OBJReader.read(modelFile, bvh, green, 25, new Vec3(-3, 0, 0));
        bvh.buildBVH();
        accel.add(bvh);
        return new StandardScene(new PerspectiveCamera(new Point(0, 4, -10), Point.ORIGIN, new Vec3(0, 5, 0), 3, 4,
                4f * height / width), List.of(light), accel);
    }
}
