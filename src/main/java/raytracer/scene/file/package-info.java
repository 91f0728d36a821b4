/**
 * Scenes read from YAML files: camera, image, lights, shapes, meshes and materials. Each section is
 * read through {@link raytracer.scene.file.Section}, which names the file and line of a bad key or value
 * and rejects keys it does not know. The kinds of material, shape and generated mesh are one file
 * each, listed in {@link raytracer.scene.file.SceneKinds}.
 *
 * <pre>{@code
 * SceneFile.Loaded s = SceneFile.load(Path.of("scenes/room.yaml"), null);  // or a SceneFileException
 * Renderer r = new Renderer(s.scene(), s.width(), s.height(), s.superSample()).sampling(s.sampling());
 * int[] pixels = TileRenderer.render(r, s.width(), s.height(), 2);
 * }</pre>
 */
package raytracer.scene.file;
