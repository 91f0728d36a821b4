# The shadow terminator: a very coarse sphere mesh (an octahedron subdivided once: 32 triangles)
# shaded smooth, lit from the side. Without an offset for shadow rays, the flat triangles shadow
# their own neighbours where the smooth normal still faces the light: dark blocks along the
# terminator. The renderer starts those rays from the point lifted toward the smooth surface
# (Hanika 2021).  java -jar target/raytracer.jar render scenes/terminator.yaml -o docs/gallery/terminator.png
image: { width: 320, height: 320, supersample: 3 }
camera: { position: [0, 0, -4.2], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 32 }
lights:
  - { position: [-8, 3, 2] }
objects:
  - { mesh: { generate: octahedron, levels: 1, smooth: true }, material: { phong: { inner: { color: [0.9, 0.75, 0.55] }, ambient: [0.04, 0.04, 0.04], diffuse: 0.9 } } }
