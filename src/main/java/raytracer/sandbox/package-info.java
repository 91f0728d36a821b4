/**
 * Running code someone handed in: a JVM of its own ({@link raytracer.sandbox.SandboxMain}) whose class
 * loader ({@link raytracer.sandbox.SandboxLoader}) shows that code the course's framework and its own
 * classes only, a fresh loader for each task, under a security manager that keeps it in its working folder
 * ({@link raytracer.sandbox.Confinement}); and the parent's side ({@link raytracer.sandbox.SandboxProcess}),
 * which starts that JVM, believes only the lines it signs ({@link raytracer.sandbox.SignedLines}), asks it
 * where a task is stuck, and ends it with every process it started.
 */
package raytracer.sandbox;
