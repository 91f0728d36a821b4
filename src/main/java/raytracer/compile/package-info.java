/**
 * The seam between the course's API and the engine (with {@link raytracer.primitive} for meshes). It
 * translates a course scene (its containers, shapes, shaders, lights and camera) into the engine's
 * description ({@link raytracer.compile.SceneCompiler}), keeps the result usable as a course
 * {@code Scene} ({@link raytracer.compile.CompiledScene}), and gives the renderer per-thread
 * {@link raytracer.compile.Tracer}s, which shade through the course's own objects whatever the
 * engine does not know.
 *
 * <p>The course's {@code Renderer} compiles its scene itself; compiling it first tells whether the
 * engine can trace it, and lets the compiled scene be kept for many renders:
 *
 * <pre>{@code
 * Scene scene = CourseScene.build((String) null, 640, 480, Vec3.ZERO, CourseScene.ModelForm.MESH).scene();
 * CompiledScene compiled = CompiledScene.of(scene);   // null: traced by its own objects instead
 * if (compiled == null)
 *     System.out.println("not compiled: " + CompiledScene.uncompiled(scene));
 * Renderer r = new Renderer(compiled != null ? compiled : scene, 640, 480, 2);
 * int[] pixels = TileRenderer.render(r, 640, 480, Runtime.getRuntime().availableProcessors());
 * }</pre>
 */
package raytracer.compile;
