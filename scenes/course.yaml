# The course's reference scene. Render it with:  java -jar target/raytracer.jar render scenes/course.yaml
# --model FILE replaces the mesh marked model: true (the course's own picture: --model ../shared/data/bunny.obj).
image: { width: 640, height: 480, supersample: 2 }
camera: { position: [0, 4, -10], lookAt: [0, 0, 0], up: [0, 5, 0], distance: 3, width: 4, height: 3 }
lights:
  - { position: [-10, 10, -10], color: [1, 1, 1] }
materials:
  yellow: { color: [1, 1, 0] }
  floor: { checkerboard: { a: black, b: white, scale: 2 } }
  blue: { phong: { inner: { color: [0, 0, 1] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.4, specular: 1.0, shininess: 15 } }
  red: { phong: { inner: { color: [1, 0, 0] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.4, specular: 1.0, shininess: 15 } }
  green: { phong: { inner: { color: [0, 1, 0] }, ambient: [0.05, 0.05, 0.05], diffuse: 1, specular: 0.5, shininess: 50 } }
objects:
  - { triangle: [[-3, 0.5, -1.5], [-1, 2.5, -1.5], [1, 0.5, -1.5]], material: yellow }
  - { plane: { normal: [0, 1, 0], point: [0, 0, 0] }, material: floor }
  - { sphere: { center: [0, 1, 0], radius: 1 }, material: blue }
  - { sphere: { center: [1, 1.3, 0], radius: 1 }, material: red }
  - { mesh: { file: pebble.obj, scale: 25, translate: [-3, 0, 0], model: true }, material: green }
