# A 22 m lattice transmission tower from the `tower` family: square, tapering from 6 m at the
# base to 1.6 m at the top, 6 panels of X-bracing, two cross-arms (at 14 m reaching 4.5 m, at
# 18 m reaching 6 m) for the conductors; on rolling terrain with every foot on the ground.
# Oaks and pines 12-40 m off, boxes (stored steel) ringed 4-9 m around it but never inside it.
# The sensor rides a climbing robot on the legs and struts, its body on the face (face_normal).
name: transmission_tower
ground:
  type: terrain
  size: [120, 120]
  cells: [120, 120]
  amplitude: 0.8
  wavelength: 30
  seed: 11
  yaw_deg: {uniform: [0, 360]}
objects:
  - type: tower
    name: tower
    base_width: 6
    top_width: 1.6
    height: 22
    panels: 6
    bracing: x
    leg_profile: {type: l_angle, size: [0.12, 0.12], thickness: 0.01}
    brace_profile: {type: l_angle, size: [0.08, 0.08], thickness: 0.006}
    arm_profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}
    arms:
      - {height: 14, reach: 4.5, depth: 1.5}
      - {height: 18, reach: 6, depth: 2}
    on_ground: true
    feet: extend
  - type: parallelepipeds
    count: {uniform: [4, 10]}
    size: [{uniform: [1, 3]}, {uniform: [0.2, 0.5]}, {uniform: [0.2, 0.5]}]
    around: tower
    distance: {uniform: [4, 9]}
    keep_out: [tower]
    keep_out_margin: 0.5
    rotation_deg: [0, 0, {uniform: [0, 360]}]
    on_ground: true
    no_overlap: true
  - type: trees
    species: {choice: [oak, pine]}
    count: {uniform: [5, 12]}
    around: tower
    distance: {uniform: [12, 40]}
    keep_out: [tower]
sensor:
  placement: on_structure
  members: {objects: [tower], roles: [leg, strut]}
  mount_height: 0.25
  jitter: 0.03
  clearance: 0.05
