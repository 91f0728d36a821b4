/**
 * Rendering a whole picture: {@link raytracer.render.TileRenderer} runs the course's
 * {@link raytracer.core.Renderer} work units on threads; {@link raytracer.render.RenderLimits} are
 * the sizes a render may have, for command-line options and scene files alike.
 */
package raytracer.render;
