/**
 * The intersection kernels: one implementation of each ray–shape test, on plain floats, shared by
 * the course's primitive classes and by anything that packs geometry into arrays. Each returns only
 * what a nearest-hit search needs (distance and surface parameters); hit records are built by the
 * caller, once, for the hit it keeps. Their error handling follows {@link raytracer.math.FloatError}.
 */
package raytracer.kernel;
