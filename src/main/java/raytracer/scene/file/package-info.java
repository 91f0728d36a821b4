/**
 * Scene files (YAML): camera, image, lights, shapes, meshes and materials. Each section is read
 * through {@link raytracer.scene.file.Section}, which names the file and line of a bad key or value
 * and rejects keys it does not know. The kinds of material, shape and generated mesh are one file
 * each, listed in {@link raytracer.scene.file.SceneKinds}.
 */
package raytracer.scene.file;
