# scenes/horizon.yaml with the same 4 x 4 samples per pixel placed as Owen-scrambled Sobol points:
# the moire turns mostly into fine noise (faint arcs remain), and the error is lower.
#   java -jar target/raytracer.jar render scenes/horizon-sobol.yaml -o docs/gallery/horizon-sobol.png
image: { width: 640, height: 480, supersample: 4, sampler: sobol, seed: 1 }
camera: { position: [0, 2, 0], lookAt: [0, 0.5, 20], up: [0, 1, 0], distance: 3, width: 4, height: 3 }
lights:
  - { position: [-10, 10, -10] }
objects:
  - { plane: { normal: [0, 1, 0], point: [0, 0, 0] }, material: { checkerboard: { a: black, b: white, scale: 0.5 } } }
