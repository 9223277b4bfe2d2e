# The paper's 21-bar reticular structure (as scenes/eval_reticular.yaml) standing on rolling terrain
# meshed finely: 708 x 708 cells, about 1M triangles. The heavy scene of tools/bench-scan.sh, and a
# harder ground for the segmenter than a flat plane.
name: terrain_reticular
ground:
  type: terrain
  size: [100, 100]
  cells: [708, 708]
  z: 0.0
  amplitude: 0.6
  wavelength: 25
  octaves: 4
  seed: 3
  reflectivity: 0.2
objects:
  - type: lattice
    class: structure
    position: [0, 0, 0.79]
    section: [0.2, 0.2]
    reflectivity: 0.45
    members:
      # 9 vertical posts, 4 m, centred on the model origin
      - {from: [-1.9, -2.1, -2.0], to: [-1.9, -2.1, 2.0]}
      - {from: [-1.9, 0, -2.0], to: [-1.9, 0, 2.0]}
      - {from: [-1.9, 2.1, -2.0], to: [-1.9, 2.1, 2.0]}
      - {from: [0, -2.1, -2.0], to: [0, -2.1, 2.0]}
      - {from: [0, 0, -2.0], to: [0, 0, 2.0]}
      - {from: [0, 2.1, -2.0], to: [0, 2.1, 2.0]}
      - {from: [1.9, -2.1, -2.0], to: [1.9, -2.1, 2.0]}
      - {from: [1.9, 0, -2.0], to: [1.9, 0, 2.0]}
      - {from: [1.9, 2.1, -2.0], to: [1.9, 2.1, 2.0]}
      # beams along x at z = 0.0
      - {from: [-2.0, -2.1, 0.0], to: [2.0, -2.1, 0.0]}
      - {from: [-2.0, 0, 0.0], to: [2.0, 0, 0.0]}
      - {from: [-2.0, 2.1, 0.0], to: [2.0, 2.1, 0.0]}
      # beams along y at z = 0.0
      - {from: [-1.9, -2.0, 0.0], to: [-1.9, 2.0, 0.0]}
      - {from: [0, -2.0, 0.0], to: [0, 2.0, 0.0]}
      - {from: [1.9, -2.0, 0.0], to: [1.9, 2.0, 0.0]}
      # beams along x at z = 1.9
      - {from: [-2.0, -2.1, 1.9], to: [2.0, -2.1, 1.9]}
      - {from: [-2.0, 0, 1.9], to: [2.0, 0, 1.9]}
      - {from: [-2.0, 2.1, 1.9], to: [2.0, 2.1, 1.9]}
      # beams along y at z = 1.9
      - {from: [-1.9, -2.0, 1.9], to: [-1.9, 2.0, 1.9]}
      - {from: [0, -2.0, 1.9], to: [0, 2.0, 1.9]}
      - {from: [1.9, -2.0, 1.9], to: [1.9, 2.0, 1.9]}
sensor:
  region: {min: [-2.5, -2.5, 0.5], max: [2.5, 2.5, 2.5]}
  rotation: uniform
  clearance: 0.1
