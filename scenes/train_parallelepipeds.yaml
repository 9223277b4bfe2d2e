# The training environments of Soler et al., ICINCO 2023 (ARCHITECTURE.md, "Scenes"), drawn afresh for every cloud:
# 20 hollow boxes of random size and uniform-SO(3) orientation, pushed >= 0.5 m off the sensor (the
# boxes stand in for structure: class parallelepiped, a positive class of the binary task); 3-7 oak
# and 3-7 pine trees 10-40 m away; one rolling terrain about 64 x 100 m with z from about -2.7 to
# 7.7 m, re-posed every cloud (x, y +- 2 m, z +- 0.5 m, yaw uniform); the sensor 2 m above the
# ground with a uniformly random orientation.
#
# Where the paper's numbers were absolute heights in their Gazebo world, heights here are measured
# from the local ground (above_ground), so boxes and sensor never end up buried in the re-posed
# terrain. Shared meshes (terrain, trees) are built once and placed as Embree instances: a fresh
# draw costs milliseconds (tools/bench-scene.sh).
name: train_parallelepipeds
ground:
  type: terrain
  size: [64, 100]
  cells: [128, 200]
  z: 2.0
  slope: [0.0, 0.062]
  amplitude: 1.9
  wavelength: 30
  octaves: 4
  seed: 7
  reflectivity: 0.2
  offset: [{uniform: [-2, 2]}, {uniform: [-2, 2]}, {uniform: [-0.5, 0.5]}]
  yaw_deg: {uniform: [0, 360]}
objects:
  - type: parallelepipeds
    count: 20
    size: [{uniform: [0.5, 2.0]}, {uniform: [0.1, 0.5]}, {uniform: [0.1, 0.5]}]
    position: {uniform: [[-10, -10, 0], [10, 10, 5]]}
    above_ground: true
    rotation: uniform
    hollow: true
    wall: 0.02
    sensor_clearance: 0.5
    class: parallelepiped
    reflectivity: 0.45
  - type: trees
    species: oak
    count: {uniform: [3, 7]}
    distance: {uniform: [10, 40]}
    scale: [{uniform: [0.8, 1.5]}, {uniform: [0.8, 1.5]}, {uniform: [0.8, 2.0]}]
  - type: trees
    species: pine
    count: {uniform: [3, 7]}
    distance: {uniform: [10, 40]}
    scale: [{uniform: [0.8, 1.5]}, {uniform: [0.8, 1.5]}, {uniform: [0.8, 2.0]}]
sensor:
  region: {min: [0, 0, 2], max: [0, 0, 2]}
  above_ground: true
  rotation: uniform
  clearance: 0.1
