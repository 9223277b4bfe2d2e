# Validation family 10 - the evaluation structure ringed by crates and boxes.
# Stands for: the paper's evaluation frame (scenes/eval_reticular.yaml: 21 bars 0.2 x 0.2 x 4 m,
# 9 posts and 12 beams, model origin 0.79 m above flat ground) in a yard where 20-40 crates,
# boxes and beams lie 1-6 m from it: four strips (one per side) of 5-10 boxes each, sections
# 0.08-0.6 m, lengths 0.3-2.5 m, resting on the ground (yaw any, tipped up to 5 deg, centres
# 4-30 cm up, so some sink into the ground and some stand on a corner), no two overlapping. The
# paper's 6 oaks and 10 pines at 8-30 m as in eval_reticular.yaml.
# Sensor: as in the paper - free inside the structure, orientation uniform on SO(3).
# Exercises: the segmenter's object test on compact and elongated boxes of member-like sections
# near the structure (the training set's clutter, but resting on the ground and close by) -
# beams 0.08-0.2 m thick are as slender as the bars. Hand-written (no generator).
name: val_eval_crates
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
  # north strip of crates and boxes, 1-6 m from the frame
  - type: parallelepipeds
    count: {uniform: [5, 10]}
    size: [{uniform: [0.3, 2.5]}, {uniform: [0.08, 0.6]}, {uniform: [0.08, 0.6]}]
    position: {uniform: [[-4, 3.2, 0.04], [4, 8.2, 0.3]]}
    above_ground: true
    rotation: rpy
    rotation_deg: [{uniform: [-5, 5]}, {uniform: [-5, 5]}, {uniform: [0, 360]}]
    no_overlap: true
    sensor_clearance: 0.5
  # south strip of crates and boxes, 1-6 m from the frame
  - type: parallelepipeds
    count: {uniform: [5, 10]}
    size: [{uniform: [0.3, 2.5]}, {uniform: [0.08, 0.6]}, {uniform: [0.08, 0.6]}]
    position: {uniform: [[-4, -8.2, 0.04], [4, -3.2, 0.3]]}
    above_ground: true
    rotation: rpy
    rotation_deg: [{uniform: [-5, 5]}, {uniform: [-5, 5]}, {uniform: [0, 360]}]
    no_overlap: true
    sensor_clearance: 0.5
  # east strip of crates and boxes, 1-6 m from the frame
  - type: parallelepipeds
    count: {uniform: [5, 10]}
    size: [{uniform: [0.3, 2.5]}, {uniform: [0.08, 0.6]}, {uniform: [0.08, 0.6]}]
    position: {uniform: [[3.0, -3.2, 0.04], [8.0, 3.2, 0.3]]}
    above_ground: true
    rotation: rpy
    rotation_deg: [{uniform: [-5, 5]}, {uniform: [-5, 5]}, {uniform: [0, 360]}]
    no_overlap: true
    sensor_clearance: 0.5
  # west strip of crates and boxes, 1-6 m from the frame
  - type: parallelepipeds
    count: {uniform: [5, 10]}
    size: [{uniform: [0.3, 2.5]}, {uniform: [0.08, 0.6]}, {uniform: [0.08, 0.6]}]
    position: {uniform: [[-8.0, -3.2, 0.04], [-3.0, 3.2, 0.3]]}
    above_ground: true
    rotation: rpy
    rotation_deg: [{uniform: [-5, 5]}, {uniform: [-5, 5]}, {uniform: [0, 360]}]
    no_overlap: true
    sensor_clearance: 0.5
  - type: trees
    species: oak
    count: 6
    distance: {uniform: [8, 30]}
    scale: [{uniform: [0.8, 1.5]}, {uniform: [0.8, 1.5]}, {uniform: [0.8, 2.0]}]
  - type: trees
    species: pine
    count: 10
    distance: {uniform: [8, 30]}
    scale: [{uniform: [0.8, 1.5]}, {uniform: [0.8, 1.5]}, {uniform: [0.8, 2.0]}]
sensor:
  region: {min: [-2.5, -2.5, 0.0], max: [2.5, 2.5, 2.5]}
  rotation: uniform
  clearance: 0.1
