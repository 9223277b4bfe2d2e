# A 20 m Warren-truss footbridge from the `truss_girder` family: two trusses 2.4 m apart, 1.8 m
# deep, 8 panels, a deck frame (cross beams and stringers) and top bracing, resting on two
# concrete abutments (class other) that stand on the terrain. Its pattern is drawn per cloud
# among Warren, Pratt and Howe. Boxes lie around it, kept clear of it; the sensor stands upright
# on the deck frame.
name: footbridge
ground:
  type: terrain
  size: [80, 80]
  cells: [160, 160]
  amplitude: 0.5
  wavelength: 20
  seed: 4
objects:
  - type: truss_girder
    name: bridge
    pattern: {choice: [warren, pratt, howe]}
    span: 20
    depth: 1.8
    width: 2.4
    panels: 8
    abutments: {size: [1.5, 3.4, {uniform: [1.0, 2.0]}]}
    chord_profile: {type: hollow_box, size: [0.2, 0.2], thickness: 0.01}
    web_profile: {type: hollow_box, size: [0.12, 0.12], thickness: 0.008}
    rotation_deg: [0, 0, {uniform: [0, 360]}]
    on_ground: true
  - type: parallelepipeds
    count: {uniform: [10, 20]}
    size: [{uniform: [0.4, 2.0]}, {uniform: [0.2, 0.8]}, {uniform: [0.2, 0.8]}]
    around: bridge
    distance: {uniform: [3, 18]}
    keep_out: [bridge]
    keep_out_margin: 0.3
    on_ground: true
  - type: trees
    species: {choice: [oak, pine]}
    count: {uniform: [4, 10]}
    around: bridge
    distance: {uniform: [15, 35]}
    keep_out: [bridge]
sensor:
  placement: on_structure
  members: {objects: [bridge], roles: [deck]}
  orientation: upright
  mount_height: 0.3
  clearance: 0.05
