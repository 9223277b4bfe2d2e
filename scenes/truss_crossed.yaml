# A single-diagonal truss - one diagonal brace on each outer face of each cell, alternating in a
# checkerboard; not X-braced (that is style: x_braced) - drawn afresh per cloud: one of the three
# published node_length/bar_width variants (2.0/0.15, 1.5/0.10, 1.0/0.05 m), 2 x 2 x 2-4 cells,
# any yaw. The sensor rides a climbing robot: it stands on a member's face, 0.25 m above it,
# jittered by up to 5 cm. Part ids: 1 vertical, 2 horizontal, 3 diagonal, 4 joint.
name: truss_crossed
ground:
  type: plane
  size: [100, 100]
  reflectivity: 0.2
objects:
  - type: truss
    style: single_diagonal   # the word 'crossed' means the same and still works
    cells: [2, 2, {uniform: [2, 4]}]
    variants: [[2.0, 0.15], [1.5, 0.10], [1.0, 0.05]]
    position: [0, 0, 0.08]
    rotation_deg: [0, 0, {uniform: [0, 360]}]
  - type: trees
    species: {choice: [oak, pine]}
    count: {uniform: [4, 10]}
    distance: {uniform: [8, 30]}
    scale: [{uniform: [0.8, 1.3]}, {uniform: [0.8, 1.3]}, {uniform: [0.8, 1.5]}]
sensor:
  placement: on_structure
  mount_height: 0.25
  jitter: 0.05
  clearance: 0.05
