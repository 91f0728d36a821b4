# A camera over a fine checkerboard (the course's, scaled to 0.5), looking towards the
# horizon, where the squares shrink below a pixel. On the course's regular grid (4 x 4 samples here)
# they alias into coherent false patterns (moire); compare scenes/horizon-sobol.yaml.
#   java -jar target/raytracer.jar render scenes/horizon.yaml -o docs/gallery/horizon.png
image: { width: 640, height: 480, supersample: 4, sampler: course }
camera: { position: [0, 2, 0], lookAt: [0, 0.5, 20], up: [0, 1, 0], distance: 3, width: 4, height: 3 }
lights:
  - { position: [-10, 10, -10] }
objects:
  - { plane: { normal: [0, 1, 0], point: [0, 0, 0] }, material: { checkerboard: { a: black, b: white, scale: 0.5 } } }
