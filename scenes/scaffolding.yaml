# Tube-and-board scaffolding from the `scaffold` family against a building wall (a box, class
# other): 4 bays of 2.5 m, 1.0 m deep, 4-6 lifts of 2 m, façade braces, boards on every lift;
# 48.3 mm tubes. It rests on the ground; the sensor stands upright on a board or a ledger. The
# boards are class other: the deck the tubes carry is not built of members (issue 10; before, they
# were structure, 67 % of its structure points).
name: scaffolding
ground:
  type: plane
  size: [80, 80]
objects:
  - type: scaffold
    name: scaffold
    bays: 4
    bay_length: 2.5
    width: 1.0
    lifts: {uniform: [4, 6]}
    lift_height: 2.0
    tube_profile: {type: round_tube, size: [0.0483, 0.0483], thickness: 0.004}
    position: [0, 0, 0.15]
    on_ground: true
    feet: rest
    boards_class: other
  - type: box
    name: building
    class: other
    size: [14, 0.4, 13]
    position: [0, 0.95, 6.5]
  - type: parallelepipeds
    count: {uniform: [5, 15]}
    size: [{uniform: [0.4, 2.0]}, {uniform: [0.2, 0.8]}, {uniform: [0.2, 0.8]}]
    centre: [0, -6, 0]
    distance: {uniform: [0, 6]}
    keep_out: [scaffold, building]
    keep_out_margin: 0.3
    on_ground: true
sensor:
  placement: on_structure
  members: {objects: [scaffold], roles: [board, ledger]}
  orientation: upright
  mount_height: 0.3
  clearance: 0.05
