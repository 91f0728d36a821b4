/**
 * The course's default implementations: the scene and object classes, the point light, the
 * accelerators ({@code SimpleAccelerator}, {@code BVHBase} of both editions, {@code BVH}), the
 * lazily tested hit ({@code LazyHitTest}), and {@code Main}, which here runs the project's command
 * line.
 */
package raytracer.core.def;
