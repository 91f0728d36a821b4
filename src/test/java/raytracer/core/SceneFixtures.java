package raytracer.core;

import java.util.Arrays;

import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.GeomFactory;
import raytracer.geom.Primitive;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;

/** Small scenes for tests, built like the course's test base builds them. */
public final class SceneFixtures {

    private SceneFixtures() {
    }

    /** A camera at (0, 0, −20) looking at the origin, the objects in a SimpleAccelerator. */
    public static Scene scene(final LightSource[] lights, final Obj... objects) {
        final SimpleAccelerator accel = new SimpleAccelerator();
        for (final Obj o : objects)
            accel.add(o);
        final Camera cam = new PerspectiveCamera(new Point(0, 0, -20), Point.ORIGIN, Vec3.Y, 3, 4, 3);
        return new StandardScene(cam, Arrays.asList(lights), accel);
    }

    public static LightSource[] light(final Point at) {
        return new LightSource[] { new PointLightSource(at, Color.WHITE) };
    }

    /** The course's Phong test surface: a big triangle in z = 0 facing −z. */
    public static Primitive phongWall() {
        final float sz = 200;
        return GeomFactory.createTriangle(new Point(sz, sz, 0), new Point(-sz, sz, 0), new Point(sz, -sz, 0));
    }

    public static Obj object(final Primitive p, final Shader s) {
        return new StandardObj(p, s);
    }
}
