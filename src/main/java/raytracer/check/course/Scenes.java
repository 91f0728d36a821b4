package raytracer.check.course;

import java.util.List;

import raytracer.core.Obj;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Scene;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardScene;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;

/** Small scenes for the shading checks: one point light, the objects in a SimpleAccelerator. */
final class Scenes {

    private Scenes() {
    }

    static Scene of(final Point light, final Color color, final Obj... objects) {
        final SimpleAccelerator accel = new SimpleAccelerator();
        for (final Obj o : objects)
            accel.add(o);
        // The camera is never asked: the checks shoot their own rays.
        return new StandardScene(new PerspectiveCamera(Point.ORIGIN, Vec3.Z, Vec3.Y, 1, 1, 1),
                List.of(new PointLightSource(light, color)), accel);
    }

    static Scene withLight(final Point light, final Obj... objects) {
        return of(light, Color.WHITE, objects);
    }
}
