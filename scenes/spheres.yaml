# Forty-nine Phong spheres on a checkerboard, in a BVH group.
image: { width: 640, height: 480, supersample: 2 }
camera: { position: [0, 6, -14], lookAt: [0, 0.5, 0], up: [0, 1, 0], fov: 45 }
lights:
  - { position: [-10, 12, -10] }
  - { position: [10, 8, -4], color: [0.25, 0.25, 0.3] }
materials:
  floor: { checkerboard: { a: black, b: { color: [0.8, 0.8, 0.8] }, scale: 2 } }
objects:
  - { plane: { normal: [0, 1, 0], point: [0, 0, 0] }, material: floor }
  - group:
      accelerator: bvh
      objects:
        - { sphere: { center: [-4.80, 0.35, -4.80], radius: 0.35 }, material: { phong: { inner: { color: [1.00, 0.25, 0.25] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-4.80, 0.47, -3.20], radius: 0.47 }, material: { phong: { inner: { color: [1.00, 0.20, 0.31] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-4.80, 0.60, -1.60], radius: 0.60 }, material: { phong: { inner: { color: [0.98, 0.15, 0.37] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-4.80, 0.35, 0.00], radius: 0.35 }, material: { phong: { inner: { color: [0.96, 0.11, 0.43] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-4.80, 0.47, 1.60], radius: 0.47 }, material: { phong: { inner: { color: [0.94, 0.07, 0.49] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-4.80, 0.60, 3.20], radius: 0.60 }, material: { phong: { inner: { color: [0.90, 0.04, 0.56] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-4.80, 0.35, 4.80], radius: 0.35 }, material: { phong: { inner: { color: [0.86, 0.02, 0.62] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-3.20, 0.47, -4.80], radius: 0.47 }, material: { phong: { inner: { color: [0.81, 0.01, 0.68] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-3.20, 0.60, -3.20], radius: 0.60 }, material: { phong: { inner: { color: [0.76, 0.00, 0.74] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-3.20, 0.35, -1.60], radius: 0.35 }, material: { phong: { inner: { color: [0.70, 0.00, 0.79] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-3.20, 0.47, 0.00], radius: 0.47 }, material: { phong: { inner: { color: [0.64, 0.01, 0.84] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-3.20, 0.60, 1.60], radius: 0.60 }, material: { phong: { inner: { color: [0.58, 0.03, 0.89] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-3.20, 0.35, 3.20], radius: 0.35 }, material: { phong: { inner: { color: [0.52, 0.06, 0.92] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-3.20, 0.47, 4.80], radius: 0.47 }, material: { phong: { inner: { color: [0.45, 0.09, 0.96] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-1.60, 0.60, -4.80], radius: 0.60 }, material: { phong: { inner: { color: [0.39, 0.13, 0.98] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-1.60, 0.35, -3.20], radius: 0.35 }, material: { phong: { inner: { color: [0.33, 0.18, 0.99] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-1.60, 0.47, -1.60], radius: 0.47 }, material: { phong: { inner: { color: [0.27, 0.23, 1.00] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-1.60, 0.60, 0.00], radius: 0.60 }, material: { phong: { inner: { color: [0.21, 0.29, 1.00] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-1.60, 0.35, 1.60], radius: 0.35 }, material: { phong: { inner: { color: [0.16, 0.35, 0.99] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-1.60, 0.47, 3.20], radius: 0.47 }, material: { phong: { inner: { color: [0.12, 0.41, 0.97] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [-1.60, 0.60, 4.80], radius: 0.60 }, material: { phong: { inner: { color: [0.08, 0.47, 0.95] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [0.00, 0.35, -4.80], radius: 0.35 }, material: { phong: { inner: { color: [0.05, 0.54, 0.91] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [0.00, 0.47, -3.20], radius: 0.47 }, material: { phong: { inner: { color: [0.03, 0.60, 0.87] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [0.00, 0.60, -1.60], radius: 0.60 }, material: { phong: { inner: { color: [0.01, 0.66, 0.83] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [0.00, 0.35, 0.00], radius: 0.35 }, material: { phong: { inner: { color: [0.00, 0.72, 0.78] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [0.00, 0.47, 1.60], radius: 0.47 }, material: { phong: { inner: { color: [0.00, 0.78, 0.72] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [0.00, 0.60, 3.20], radius: 0.60 }, material: { phong: { inner: { color: [0.01, 0.83, 0.66] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [0.00, 0.35, 4.80], radius: 0.35 }, material: { phong: { inner: { color: [0.03, 0.87, 0.60] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [1.60, 0.47, -4.80], radius: 0.47 }, material: { phong: { inner: { color: [0.05, 0.91, 0.54] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [1.60, 0.60, -3.20], radius: 0.60 }, material: { phong: { inner: { color: [0.08, 0.95, 0.47] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [1.60, 0.35, -1.60], radius: 0.35 }, material: { phong: { inner: { color: [0.12, 0.97, 0.41] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [1.60, 0.47, 0.00], radius: 0.47 }, material: { phong: { inner: { color: [0.16, 0.99, 0.35] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [1.60, 0.60, 1.60], radius: 0.60 }, material: { phong: { inner: { color: [0.21, 1.00, 0.29] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [1.60, 0.35, 3.20], radius: 0.35 }, material: { phong: { inner: { color: [0.27, 1.00, 0.23] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [1.60, 0.47, 4.80], radius: 0.47 }, material: { phong: { inner: { color: [0.33, 0.99, 0.18] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [3.20, 0.60, -4.80], radius: 0.60 }, material: { phong: { inner: { color: [0.39, 0.98, 0.13] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [3.20, 0.35, -3.20], radius: 0.35 }, material: { phong: { inner: { color: [0.45, 0.96, 0.09] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [3.20, 0.47, -1.60], radius: 0.47 }, material: { phong: { inner: { color: [0.52, 0.92, 0.06] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [3.20, 0.60, 0.00], radius: 0.60 }, material: { phong: { inner: { color: [0.58, 0.89, 0.03] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [3.20, 0.35, 1.60], radius: 0.35 }, material: { phong: { inner: { color: [0.64, 0.84, 0.01] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [3.20, 0.47, 3.20], radius: 0.47 }, material: { phong: { inner: { color: [0.70, 0.79, 0.00] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [3.20, 0.60, 4.80], radius: 0.60 }, material: { phong: { inner: { color: [0.76, 0.74, 0.00] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [4.80, 0.35, -4.80], radius: 0.35 }, material: { phong: { inner: { color: [0.81, 0.68, 0.01] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [4.80, 0.47, -3.20], radius: 0.47 }, material: { phong: { inner: { color: [0.86, 0.62, 0.02] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [4.80, 0.60, -1.60], radius: 0.60 }, material: { phong: { inner: { color: [0.90, 0.56, 0.04] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [4.80, 0.35, 0.00], radius: 0.35 }, material: { phong: { inner: { color: [0.94, 0.49, 0.07] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [4.80, 0.47, 1.60], radius: 0.47 }, material: { phong: { inner: { color: [0.96, 0.43, 0.11] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [4.80, 0.60, 3.20], radius: 0.60 }, material: { phong: { inner: { color: [0.98, 0.37, 0.15] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
        - { sphere: { center: [4.80, 0.35, 4.80], radius: 0.35 }, material: { phong: { inner: { color: [1.00, 0.31, 0.20] }, ambient: [0.05, 0.05, 0.05], diffuse: 0.8, specular: 0.6, shininess: 40 } } }
