/**
 * A pixel's colour from its samples: {@link raytracer.pixels.Sampling} says where they go and when a
 * pixel stops taking them ({@link raytracer.pixels.StopRule}: all of them, the corner rule, an error
 * below a threshold); {@link raytracer.pixels.PixelLoop} takes them from one thread's
 * {@link raytracer.compile.Tracer} and keeps the course's running mean. The course's
 * {@link raytracer.core.Renderer} is a facade over this package:
 *
 * <pre>{@code
 * // Sobol points, 8 x 8 at most, until a pixel's standard error is below 16 of 255 levels:
 * Sampling sobol = new Sampling(SamplePattern.SOBOL, 1, new StopRule.ErrorBelow(16, 8));
 * Renderer r = new Renderer(scene, 1920, 1080, 8).sampling(sobol);
 * }</pre>
 */
package raytracer.pixels;
