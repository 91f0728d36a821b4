package raytracer.check.course;

import java.util.List;

import raytracer.core.Shader;
import raytracer.math.Color;
import raytracer.shade.SingleColor;

/**
 * The behaviour section: the course's documented semantics, case by case, in the report's order;
 * the checks themselves are by subject ({@link GeometryChecks}, {@link ShaderChecks},
 * {@link ObjReaderChecks}, {@link BvhChecks}).
 */
final class BehaviourChecks {

    static final float INF = Float.POSITIVE_INFINITY;

    private BehaviourChecks() {
    }

    /** A plain shader, made by each check (not when the catalog is read: it may be the implementation's). */
    static Shader gray() {
        return new SingleColor(Color.GRAY);
    }

    static List<Check> all() {
        return List.of(course("plane-hits", CourseText.PLANE, setup -> GeometryChecks.planeHits()),
                beyond("plane-normal-side", "the normal a plane's hit reports, from above and from below: the "
                        + "plane's own both times, not turned towards the ray; the course's text leaves which way a "
                        + "plane's normal points open (\"an arbitrary point p_e is chosen\"), and so does this check "
                        + "for the order of three points", setup -> GeometryChecks.planeNormalSide()),
                course("plane-uv", CourseText.PLANE_UV, setup -> GeometryChecks.planeUv()),
                course("hit-ranges", CourseText.HIT_RANGE, setup -> GeometryChecks.ranges()),
                course("sphere-hits", CourseText.SPHERE, setup -> GeometryChecks.sphereHits()),
                course("sphere-normal-uv", CourseText.SPHERE_NORMAL_UV, setup -> GeometryChecks.sphereNormalUv()),
                beyond("triangle-hits", "the framework's Triangle, which the course hands out written: a test of the "
                        + "framework on the class path, not of a solution", setup -> GeometryChecks.triangleHits()),
                course("equals-hashcode", CourseText.EQUALS, setup -> GeometryChecks.equalsHashCode()),
                beyond("geom-factory-errors", "arguments that describe no shape (null, not finite, collinear points, a "
                        + "zero normal, a radius ≤ 0): the course's GeomFactory Javadoc states no exception",
                        setup -> GeometryChecks.geomFactoryErrors()),
                course("shader-factory-errors", CourseText.SHADER_FACTORY, setup -> ShaderChecks.shaderFactoryErrors()),
                course("obj-reader", CourseText.OBJ_READER, ObjReaderChecks::objReader),
                course("obj-reader-twice", CourseText.OBJ_READER_EACH, ObjReaderChecks::objReaderTwice),
                beyond("obj-reader-file-name", "read(String) given a null or empty name: the Javadoc asks for "
                        + "IllegalArgumentException, but the course's skeleton hands that overload out written, as "
                        + "read(new FileInputStream(filename), ...), so it is not the solution's code; and, for a "
                        + "solution of the 2015–2021 BVHBase, read(InputStream) given null, which the 2015 Javadoc "
                        + "does not name (its clause speaks of the file name)",
                        setup -> ObjReaderChecks.objReaderFileName()),
                course("bvh-parts", CourseText.BVH_PARTS, setup -> BvhChecks.bvhParts()),
                course("bvh-build", CourseText.BVH_BUILD, setup -> BvhChecks.bvhBuild()),
                course("bvh-structure", CourseText.BVH_BUILD, setup -> BvhChecks.bvhStructure()),
                course("bvh-termination", CourseText.BVH_TERMINATION, setup -> BvhChecks.bvhTermination()),
                beyond("bvh-empty", "a BVH without objects, built and searched: no scene of the course makes one",
                        setup -> BvhChecks.bvhEmpty()),
                course("single-color-checkerboard", CourseText.SHADERS, setup -> ShaderChecks.singleColorAndCheckerBoard()),
                course("phong", CourseText.PHONG, setup -> ShaderChecks.phong()));
    }

    private static Check course(final String name, final String citation, final Check.Body body) {
        return new Check(Catalog.BEHAVIOUR, name, Basis.course(citation), body);
    }

    private static Check beyond(final String name, final String reason, final Check.Body body) {
        return new Check(Catalog.BEHAVIOUR, name, Basis.beyond(reason), body);
    }
}
