package raytracer.bench;

import java.io.FileNotFoundException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import raytracer.core.LightSource;
import raytracer.core.PerspectiveCamera;
import raytracer.core.Scene;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;
import raytracer.mesh.TriangleMesh;
import raytracer.scene.CourseScene;
import raytracer.scene.ModelSource;
import raytracer.scene.Models;
import raytracer.shade.ShaderFactory;
import raytracer.shade.SingleColor;

/** The benchmark's scenes, each built by the project's own code with fixed parameters. */
enum BenchScene {

    /** The course scene; the course's bunny when ../shared has it, else the bundled pebble. */
    COURSE("course") {
        @Override
        ModelSource model(final boolean quick) {
            return Files.exists(BUNNY) ? ModelSource.file(BUNNY.toString()) : ModelSource.bundled();
        }
    },
    /** A generated ball of a million triangles in the bunny's place; same camera and light. */
    BIGMESH("bigmesh") {
        /** Generated once per size: the table, the ground truth and every configuration ask for it. */
        private final ModelSource[] balls = new ModelSource[2];

        @Override
        synchronized ModelSource model(final boolean quick) {
            final int k = quick ? 1 : 0;
            if (balls[k] == null) {
                final TriangleMesh ball = quick ? Models.bumpyBall(100, 100) : Models.bumpyBall(708, 708);
                balls[k] = ModelSource.mesh("bumpy ball (" + ball.triangleCount() + " triangles)", ball);
            }
            return balls[k];
        }
    },
    /** The course scene (bundled model) moved by (10⁴, 10⁴, 10⁴), camera and light with it. */
    FAR("far") {
        @Override
        ModelSource model(final boolean quick) {
            return ModelSource.bundled();
        }

        @Override
        Vec3 offset() {
            return new Vec3(1e4f, 1e4f, 1e4f);
        }
    },
    /** A camera a hand's breadth over the checkerboard, looking at the horizon: aliasing everywhere. */
    HORIZON("horizon") {
        @Override
        ModelSource model(final boolean quick) {
            return null;
        }

        @Override
        Scene build(final CourseScene.ModelForm form, final int width, final int height, final boolean quick) {
            final SimpleAccelerator accel = new SimpleAccelerator();
            accel.add(new StandardObj(GeomFactory.createPlane(Vec3.Y, Point.ORIGIN), ShaderFactory
                    .createCheckerBoard(new SingleColor(Color.BLACK), new SingleColor(Color.WHITE), 2f)));
            final List<LightSource> lights = List.of(new PointLightSource(new Point(-10, 10, -10), Color.WHITE));
            return new StandardScene(new PerspectiveCamera(new Point(0, 0.3f, 0), new Point(0, 0.2f, 100), Vec3.Y, 3, 4,
                    4f * height / width), lights, accel);
        }
    };

    static final Path BUNNY = Path.of("../shared/data/bunny.obj");

    final String id;

    BenchScene(final String id) {
        this.id = id;
    }

    /** The model in the bunny's place, or null for a scene without one. */
    abstract ModelSource model(boolean quick);

    Vec3 offset() {
        return Vec3.ZERO;
    }

    Scene build(final CourseScene.ModelForm form, final int width, final int height, final boolean quick)
            throws FileNotFoundException {
        return CourseScene.build(model(quick), width, height, offset(), form).scene();
    }

    /** What the model is, for the table. */
    String modelName(final boolean quick) {
        final ModelSource m = model(quick);
        return m == null ? "no model" : m.name();
    }

    static BenchScene byId(final String id) {
        for (final BenchScene s : values())
            if (s.id.equals(id))
                return s;
        throw new IllegalArgumentException("unknown scene '" + id + "' (course, bigmesh, far, horizon)");
    }
}
