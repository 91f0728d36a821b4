/**
 * The course's immutable values: points, vectors, rays, colours, orthonormal bases, and
 * {@link raytracer.math.Constants#EPS}. {@link raytracer.math.FloatError} holds the project's one
 * floating-point policy: error bounds of computed points and the origin offset of spawned rays.
 */
package raytracer.math;
