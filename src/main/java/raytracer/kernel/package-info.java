/**
 * The kernels: one implementation of each ray–shape test, of a hit's surface
 * ({@link raytracer.kernel.SurfaceKernel}) and of the shaders' arithmetic
 * ({@link raytracer.kernel.ShadingKernel}), on plain floats, shared by the course's classes and by
 * the engine, which packs geometry into arrays. The ray tests return only what a nearest-hit search
 * needs (distance and surface parameters); hit records are built by the caller, once, for the hit
 * it keeps. Their error handling follows {@link raytracer.math.FloatError}.
 */
package raytracer.kernel;
