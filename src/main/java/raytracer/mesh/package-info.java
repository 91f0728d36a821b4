/**
 * Triangle meshes: OBJ files read and written, a mesh as one primitive
 * ({@link raytracer.mesh.MeshPrimitive}) with its own search, and the order in which the course's
 * BVH of the same triangles would break ties ({@link raytracer.mesh.CourseBvhOrder}).
 */
package raytracer.mesh;
