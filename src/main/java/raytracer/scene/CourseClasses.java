package raytracer.scene;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;

import raytracer.core.OBJReader;
import raytracer.core.PerspectiveCamera;
import raytracer.core.def.BVH;
import raytracer.core.def.PointLightSource;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Vec3;
import raytracer.provenance.Own;
import raytracer.shade.ShaderFactory;
import raytracer.shade.SingleColor;

/**
 * Which of the classes the course scene is made of the class path holds from elsewhere than this
 * project: a student's impl folder (or a copy of the course's framework) put before the project's jar.
 * Classes are told apart by identity ({@link Own}), not by name; the shapes and shaders are asked of
 * the factories, so a student's Plane behind the project's GeomFactory counts too.
 */
public final class CourseClasses {

    private CourseClasses() {
    }

    /** The simple names of the course scene's classes that are not the project's, in the course's order. */
    public static List<String> notTheProjects() {
        final List<String> names = new ArrayList<>();
        klass(names, "GeomFactory", GeomFactory.class);
        made(names, "Triangle", () -> GeomFactory.createTriangle(Point.ORIGIN, new Point(1, 0, 0), new Point(0, 1, 0)));
        made(names, "Plane", () -> GeomFactory.createPlane(Vec3.Y, Point.ORIGIN));
        made(names, "Sphere", () -> GeomFactory.createSphere(Point.ORIGIN, 1));
        klass(names, "ShaderFactory", ShaderFactory.class);
        made(names, "CheckerBoard", () -> ShaderFactory.createCheckerBoard(new SingleColor(Color.BLACK),
                new SingleColor(Color.WHITE), 2));
        made(names, "Phong", () -> ShaderFactory.createPhong(new SingleColor(Color.GREEN), Color.BLACK, 1, 1, 1));
        klass(names, "OBJReader", OBJReader.class);
        klass(names, "BVH", BVH.class);
        klass(names, "SingleColor", SingleColor.class);
        klass(names, "SimpleAccelerator", SimpleAccelerator.class);
        klass(names, "StandardObj", StandardObj.class);
        klass(names, "StandardScene", StandardScene.class);
        klass(names, "PointLightSource", PointLightSource.class);
        klass(names, "PerspectiveCamera", PerspectiveCamera.class);
        return names;
    }

    private static void klass(final List<String> names, final String name, final Class<?> c) {
        if (!Own.is(c))
            names.add(name);
    }

    /** A class known only through what a factory makes; a factory that fails is not the project's either. */
    private static void made(final List<String> names, final String name, final Supplier<Object> factory) {
        Object made;
        try {
            made = factory.get();
        } catch (final RuntimeException | LinkageError e) {
            made = null;
        }
        if (!Own.is(made))
            names.add(name);
    }
}
