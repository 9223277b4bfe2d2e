# The successor work's training environments (ARCHITECTURE.md, "Scenes"), drawn afresh per cloud: 100 boxes
# 0.4-3.0 m long with 0.05-0.3 m sections (solid, uniform-SO(3) orientation, not overlapping,
# pushed >= 0.5 m off the sensor), 50 trees at scale 0.5-3 within +-50 m, the sensor 1-2 m above
# rolling ground with any orientation.
name: train_successor
ground:
  type: terrain
  size: [110, 110]
  cells: [220, 220]
  amplitude: 1.2
  wavelength: 30
  octaves: 4
  seed: 21
  reflectivity: 0.2
  offset: [{uniform: [-2, 2]}, {uniform: [-2, 2]}, 0]
  yaw_deg: {uniform: [0, 360]}
objects:
  - type: parallelepipeds
    count: 100
    size: [{uniform: [0.4, 3.0]}, {uniform: [0.05, 0.3]}, {uniform: [0.05, 0.3]}]
    position: {uniform: [[-15, -15, 0], [15, 15, 4]]}
    above_ground: true
    rotation: uniform
    no_overlap: true
    sensor_clearance: 0.5
  - type: trees
    species: {choice: [oak, pine]}
    count: 50
    position: {uniform: [[-50, -50, 0], [50, 50, 0]]}
    scale: [{uniform: [0.5, 3.0]}, {uniform: [0.5, 3.0]}, {uniform: [0.5, 3.0]}]
sensor:
  region: {min: [0, 0, 1], max: [0, 0, 2]}
  above_ground: true
  rotation: uniform
  clearance: 0.1
