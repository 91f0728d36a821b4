package raytracer.scene.file;

import raytracer.core.Shader;

/**
 * A kind of material a scene file can hold: the key that introduces it, an example of it, and how
 * it is read. Each kind is a file of its own and a line of {@link SceneKinds}; docs/scenes.md
 * describes it (SceneKindsTest holds both to that). A shader the engine does not know is shaded by
 * its own code, so a kind needs nothing more to render.
 */
interface MaterialKind {

    /** The key that introduces a material of this kind ({@code phong}). */
    String key();

    /** A material of this kind in YAML's flow style: what SceneKindsTest renders on every shape kind. */
    String example();

    /** The shader that the material m describes under {@link #key()}; its inner materials are read through materials. */
    Shader read(Section m, SceneMaterials materials);
}
