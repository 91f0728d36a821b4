# A million triangles: a generated bumpy ball (1,001,112 triangles) in the course's light.
image: { width: 640, height: 480, supersample: 1 }
camera: { position: [0, 2.5, -7], lookAt: [0, 1.3, 0], up: [0, 1, 0], fov: 40 }
lights:
  - { position: [-10, 10, -10] }
  - { position: [8, 6, -6], color: [0.3, 0.3, 0.4] }
materials:
  floor: { checkerboard: { a: { color: [0.15, 0.15, 0.2] }, b: white, scale: 1 } }
  clay: { phong: { inner: { color: [0.85, 0.55, 0.35] }, ambient: [0.04, 0.04, 0.04], diffuse: 0.9, specular: 0.3, shininess: 30 } }
objects:
  - { plane: { normal: [0, 1, 0], point: [0, 0, 0] }, material: floor }
  - { mesh: { generate: bumpy-ball, rings: 708, segments: 708, scale: 16, translate: [0.3, 0, 0] }, material: clay }
