# A coarse sphere mesh (an octahedron subdivided twice: 128 triangles) shaded flat, the same mesh
# shaded smooth, and the analytic sphere, under a low light that puts the terminator across them.
# Render it with:  java -jar target/raytracer.jar render scenes/smooth.yaml -o docs/gallery/smooth.png
image: { width: 640, height: 240, supersample: 3 }
camera: { position: [0, 0.6, -9], lookAt: [0, 0, 0], up: [0, 1, 0], fov: 24 }
lights:
  - { position: [-1, 7, -4] }
materials:
  clay: { phong: { inner: { color: [0.9, 0.75, 0.55] }, ambient: [0.04, 0.04, 0.04], diffuse: 0.9, specular: 0.3, shininess: 30 } }
objects:
  - { mesh: { generate: octahedron, levels: 2, translate: [-2.4, 0, 0], smooth: false }, material: clay }
  - { mesh: { generate: octahedron, levels: 2, translate: [0, 0, 0], smooth: true }, material: clay }
  - { sphere: { center: [2.4, 0, 0], radius: 1 }, material: clay }
  - { plane: { normal: [0, 1, 0], point: [0, -1, 0] }, material: { checkerboard: { a: { color: [0.25, 0.25, 0.28] }, b: { color: [0.35, 0.35, 0.38] }, scale: 1 } } }
