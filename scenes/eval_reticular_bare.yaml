# The evaluation environment of Soler et al., ICINCO 2023 (ARCHITECTURE.md, "Scenes"): one reticular structure of
# 21 bars 0.2 x 0.2 x 4 m - 9 vertical posts at x in {-1.9, 0, 1.9}, y in {-2.1, 0, 2.1} and 6 beams
# along x plus 6 along y at z = 0 and 1.9 m in the model frame - with the model origin 0.79 m above
# flat ground (the posts' lower 1.21 m are buried, as in the authors' world). The sensor stands
# inside the structure at a seeded random position with a uniformly random orientation. No trees:
# the fixed structure alone (eval_reticular.yaml is the paper's world, with its trees).
name: eval_reticular_bare
ground:
  type: plane
  size: [100, 100]
  z: 0.0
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
  region: {min: [-2.5, -2.5, 0.0], max: [2.5, 2.5, 2.5]}
  rotation: uniform
  clearance: 0.1
