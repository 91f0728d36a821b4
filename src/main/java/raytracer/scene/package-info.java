/**
 * What the project's command line makes of the course Main's scene ({@code raytracer.course}): that
 * scene with a chosen model in the bunny's place ({@link raytracer.scene.CourseScene}), where the
 * model comes from and which of the scene's classes a user's class path replaced, the project's
 * generated models, and what a scene's meshes are made of, for the reports. Scenes read from files
 * are in {@code raytracer.scene.file}.
 */
package raytracer.scene;
