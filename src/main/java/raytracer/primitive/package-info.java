/**
 * Meshes as course primitives, the bridge between the course's classes and the engine for them: a
 * whole mesh as one primitive ({@link raytracer.primitive.MeshPrimitive}) with its own engine search,
 * its shaders face by face ({@link raytracer.primitive.FaceMaterials}), a mesh the course's way, one
 * {@code StandardObj} per triangle ({@link raytracer.primitive.CourseTriangles}), the order in which
 * the course's BVH of the same triangles would break ties ({@link raytracer.primitive.CourseBvhOrder}),
 * and a primitive seen from both sides ({@link raytracer.primitive.TwoSided}).
 */
package raytracer.primitive;
