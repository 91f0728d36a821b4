/**
 * The seam between the course's API and the engine (with {@link raytracer.mesh} for meshes). It
 * translates a course scene (its containers, shapes, shaders, lights and camera) into the engine's
 * description ({@link raytracer.compile.SceneCompiler}), keeps the result usable as a course
 * {@code Scene} ({@link raytracer.compile.CompiledScene}), and gives the renderer per-thread
 * {@link raytracer.compile.Tracer}s, which shade through the course's own objects whatever the
 * engine does not know.
 */
package raytracer.compile;
