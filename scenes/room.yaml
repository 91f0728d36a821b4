# A checkerboard room: floor, walls and ceiling as planes (some by three points), lit from inside.
image: { width: 640, height: 480, supersample: 2 }
camera: { position: [0, 2.2, -4.5], lookAt: [0, 1.2, 2], up: [0, 1, 0], fov: 60 }
lights:
  - { position: [0, 3.5, 0], color: [0.9, 0.9, 0.85] }
  - { position: [-2, 1, -3], color: [0.2, 0.2, 0.25] }
materials:
  tiles: { checkerboard: { a: { color: [0.1, 0.1, 0.12] }, b: { color: [0.9, 0.9, 0.85] }, scale: 1 } }
  lit-tiles: { phong: { inner: tiles, ambient: [0.08, 0.08, 0.08], diffuse: 0.8, specular: 0, shininess: 1 } }
  wall: { phong: { inner: { checkerboard: { a: { color: [0.7, 0.3, 0.3] }, b: { color: [0.8, 0.7, 0.6] }, scale: 0.5 } }, ambient: [0.1, 0.1, 0.1], diffuse: 0.7 } }
  gold: { phong: { inner: { color: [0.9, 0.7, 0.2] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.6, specular: 1, shininess: 60 } }
  jade: { phong: { inner: { color: [0.2, 0.7, 0.5] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.4, shininess: 20 } }
objects:
  - { plane: { normal: [0, 1, 0], point: [0, 0, 0] }, material: lit-tiles }
  - { plane: { normal: [0, -1, 0], point: [0, 4, 0] }, material: lit-tiles }
  - { plane: { points: [[0, 0, 4], [0, 1, 4], [1, 0, 4]] }, material: wall }
  - { plane: { normal: [1, 0, 0], point: [-3, 0, 0] }, material: wall }
  - { plane: { normal: [-1, 0, 0], point: [3, 0, 0] }, material: wall }
  - { sphere: { center: [-1, 0.8, 1.5], radius: 0.8 }, material: gold }
  - { mesh: { generate: pebble, scale: 12, translate: [1.2, 0, 1] }, material: jade }
  - { triangle: [[-0.5, 0, 3], [0.5, 0, 3], [0, 1.5, 3.5]], material: { color: [0.3, 0.3, 0.9] } }
