/**
 * Triangle meshes: OBJ files read and written (with texture coordinates and the materials the
 * faces ask for), MTL material libraries read, a mesh's shaders face by face
 * ({@link raytracer.mesh.FaceMaterials}), a mesh as one primitive
 * ({@link raytracer.mesh.MeshPrimitive}) with its own search, and the order in which the course's
 * BVH of the same triangles would break ties ({@link raytracer.mesh.CourseBvhOrder}).
 */
package raytracer.mesh;
