/**
 * A pixel's colour from its samples: {@link raytracer.pixels.Sampling} says where they go and when a
 * pixel stops taking them ({@link raytracer.pixels.StopRule}: all of them, the corner rule, an error
 * below a threshold); {@link raytracer.pixels.PixelLoop} takes them from one thread's
 * {@link raytracer.compile.Tracer} and keeps the course's running mean. The course's
 * {@link raytracer.core.Renderer} is a facade over this package.
 */
package raytracer.pixels;
