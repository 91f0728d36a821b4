/**
 * The render engine, in numbers only: a scene's shapes in flat arrays under one bounding volume
 * hierarchy ({@link raytracer.engine.Shapes}), its shaders as a table
 * ({@link raytracer.engine.Materials}), its camera and point lights as floats, and a per-thread
 * {@link raytracer.engine.SampleTracer} that turns a ray into a colour without allocating. It
 * computes what the course's classes compute, operation for operation, so its pictures are the
 * course path's to the bit. It knows nothing of the course's classes; {@code raytracer.compile}
 * translates a course scene into it.
 */
package raytracer.engine;
