/**
 * The scenes the project renders: the course Main's scene with the model in the bunny's place
 * ({@link raytracer.scene.CourseScene}), where that model comes from, and which of the scene's
 * classes a user's class path replaced.
 */
package raytracer.scene;
