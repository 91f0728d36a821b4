/**
 * The course's core: scenes, objects, hits, shaders, cameras, light sources, and the course's
 * {@link raytracer.core.Renderer}, which here is a facade over the project's pixel loops
 * ({@link raytracer.pixels}) and engine ({@link raytracer.compile}). The names, members and
 * behaviour are the course framework's ({@code docs/course-compat.md}).
 */
package raytracer.core;
