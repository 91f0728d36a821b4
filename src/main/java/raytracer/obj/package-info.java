/**
 * The Wavefront OBJ and MTL formats: OBJ files read into and written from a
 * {@link raytracer.mesh.TriangleMesh} ({@link raytracer.obj.ObjParser}, {@link raytracer.obj.ObjWriter}),
 * the materials a file's faces ask for ({@link raytracer.obj.MaterialUse}) and material libraries
 * read ({@link raytracer.obj.MtlParser}).
 */
package raytracer.obj;
