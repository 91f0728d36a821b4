package raytracer.scene.file;

import raytracer.geom.Primitive;

/**
 * A kind of shape a scene file's object can be: the key that introduces it, an example of it, and
 * how it is read. Each kind is a file of its own and a line of {@link SceneKinds}; docs/scenes.md
 * describes it (SceneKindsTest holds both to that).
 */
interface ShapeKind {

    /** The key that introduces an object of this kind ({@code sphere}). */
    String key();

    /** The shape's entry of an object in YAML's flow style ({@code sphere: {...}}): what SceneKindsTest renders. */
    String example();

    /** The primitive that the object o describes under {@link #key()}; meshes read model files. */
    Primitive read(Section o, SceneMeshes meshes);
}
