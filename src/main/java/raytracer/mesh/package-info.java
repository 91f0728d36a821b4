/**
 * The triangle mesh as a value: {@link raytracer.mesh.TriangleMesh} (flat arrays, with normals and
 * texture coordinates, and its transforms), the rotations that turn a model upright
 * ({@link raytracer.mesh.Orientation}) and generated meshes ({@link raytracer.mesh.SubdividedOctahedron}).
 */
package raytracer.mesh;
