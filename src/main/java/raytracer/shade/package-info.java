/**
 * The course's shaders: a single colour, the checkerboard, Phong with shadows, and their factory.
 * The project's shaders are {@link raytracer.shade.CompilableShader}s, which the engine can shade
 * itself with the same arithmetic; any other shader is run as it is.
 */
package raytracer.shade;
