/**
 * The render engine, in numbers only: a scene's shapes in flat arrays under one bounding volume
 * hierarchy ({@link raytracer.engine.Shapes}), its shaders as a table
 * ({@link raytracer.engine.Materials}), its camera and point lights as floats, and a per-thread
 * {@link raytracer.engine.SampleTracer} that turns a ray into a colour without allocating. It
 * computes what the course's classes compute, operation for operation, so its pictures are the
 * course path's to the bit. It knows nothing of the course's classes; {@code raytracer.compile}
 * translates a course scene into it.
 *
 * <p>How to use the search on its own:
 *
 * <pre>{@code
 * ShapesBuilder b = new ShapesBuilder();
 * b.source();                                  // shapes of one object: ties go to earlier sources
 * b.triangle(-1, -1, 2, 0, 1, 2, 1, -1, 2);
 * b.sphere(0, 0, 5, 1);
 * Shapes shapes = b.build();
 * Query q = shapes.query();                    // one per thread; searching allocates nothing
 * if (shapes.nearest(q.set(0, 0, 0, 0, 0, 1), 0, Float.POSITIVE_INFINITY))
 *     System.out.println(q.kind() + " " + q.index() + " at " + q.t());
 * }</pre>
 */
package raytracer.engine;
