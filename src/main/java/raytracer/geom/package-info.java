/**
 * The course's geometry: primitives (plane, sphere, triangle), their boxes and the factory. The
 * project's primitives are also {@link raytracer.geom.FlatPrimitive}s, which describe their shapes
 * as plain numbers to the engine; their ray tests are the kernels of {@link raytracer.kernel}, the
 * same arithmetic the engine runs.
 */
package raytracer.geom;
