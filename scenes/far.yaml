# The course scene a hundred thousand units from the origin, on every axis: it looks the same.
image: { width: 640, height: 480, supersample: 2 }
camera: { position: [100000, 100004, 99990], lookAt: [100000, 100000, 100000], up: [0, 5, 0], distance: 3, width: 4, height: 3 }
lights:
  - { position: [99990, 100010, 99990] }
materials:
  yellow: { color: [1, 1, 0] }
  floor: { checkerboard: { a: black, b: white, scale: 2 } }
  blue: { phong: { inner: { color: [0, 0, 1] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.4, specular: 1.0, shininess: 15 } }
  red: { phong: { inner: { color: [1, 0, 0] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.4, specular: 1.0, shininess: 15 } }
  green: { phong: { inner: { color: [0, 1, 0] }, ambient: [0.05, 0.05, 0.05], diffuse: 1, specular: 0.5, shininess: 50 } }
objects:
  - { triangle: [[99997, 100000.5, 99998.5], [99999, 100002.5, 99998.5], [100001, 100000.5, 99998.5]], material: yellow }
  - { plane: { normal: [0, 1, 0], point: [100000, 100000, 100000] }, material: floor }
  - { sphere: { center: [100000, 100001, 100000], radius: 1 }, material: blue }
  - { sphere: { center: [100001, 100001.3, 100000], radius: 1 }, material: red }
  - { mesh: { file: pebble.obj, scale: 25, translate: [99997, 100000, 100000], model: true }, material: green }
