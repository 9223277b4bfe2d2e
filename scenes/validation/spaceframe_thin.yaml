# Validation family 7 - thin-tube space frame whose bottom layer lies directly on the ground.
# Stands for: a light double-layer tube grid (a play-frame / exhibition stand / roof module
# before lifting) of 30-60 mm round tubes with node cubes: 3-7 x 3-7 cells of 0.6-1.2 m, one or
# two layers high, every vertical cell face braced (one diagonal, alternating, or X), drawn per
# cloud (cells, node length, tube size, bracing, yaw, shift). Its frame origin sits 22 mm up,
# so the bottom-layer tubes rest on the flat ground (the thickest sink 8 mm into it, the
# thinnest clear it by 7 mm). Stones, a bench-like box and trees around it.
# Sensor: on_structure (a small robot on a tube, 20 cm off it, jittered 3 cm).
# Exercises: members only a few pixels wide; a whole layer of structure in contact with the
# ground plane - a ground fit with a generous distance (the authors' 0.5 m) swallows it, and
# a height-above-ground rule cannot separate it; long horizontal tubes seen at grazing angles.
# Hand-written (no generator): the truss object draws everything.
name: val_spaceframe_thin
ground:
  type: plane
  size: [100, 100]
  reflectivity: 0.2
objects:
  - type: truss
    style: {choice: [crossed, x_braced]}
    cells: [{uniform: [3, 7]}, {uniform: [3, 7]}, {uniform: [1, 2]}]
    node_length: {uniform: [0.6, 1.2]}
    bar_width: {uniform: [0.03, 0.06]}
    braced_faces: all
    joints: true
    profile: {type: round_tube, thickness: 0.003}
    position: [{uniform: [-1, 1]}, {uniform: [-1, 1]}, 0.022]
    rotation_deg: [0, 0, {uniform: [0, 360]}]
    reflectivity: 0.5
  # stones and gravel heaps (parallelepiped) lying around it
  - type: parallelepipeds
    count: {uniform: [6, 16]}
    size: [{uniform: [0.1, 0.6]}, {uniform: [0.1, 0.5]}, {uniform: [0.05, 0.3]}]
    position: {uniform: [[-12, -12, 0.0], [12, 12, 0.1]]}
    above_ground: true
    rotation: rpy
    rotation_deg: [{uniform: [-10, 10]}, {uniform: [-10, 10]}, {uniform: [0, 360]}]
    no_overlap: true
    sensor_clearance: 0.5
    reflectivity: 0.3
  # a bench / storage box (other) near the frame
  - type: box
    class: other
    size: [{uniform: [1.5, 2.5]}, {uniform: [0.4, 0.8]}, {uniform: [0.4, 0.9]}]
    position: [{uniform: [6, 9]}, {uniform: [-6, 6]}, 0.3]
    rotation_deg: [0, 0, {uniform: [0, 360]}]
  - type: trees
    species: {choice: [oak, pine]}
    count: {uniform: [4, 10]}
    distance: {uniform: [9, 30]}
    scale: [{uniform: [0.7, 1.3]}, {uniform: [0.7, 1.3]}, {uniform: [0.7, 1.6]}]
sensor:
  placement: on_structure
  mount_height: 0.2
  jitter: 0.03
  clearance: 0.05
