# A lattice transmission tower (pylon) written node by node with L-angle members, as such towers
# are built: four legs tapering from 6 m square at the base to 1.6 m at 22 m, horizontal struts and
# X-bracing on every face of each of the four panels, and a cross-arm at 18 m reaching 6 m either
# side for the conductors. Legs are 120 x 120 x 10 mm angles, struts and braces 80 x 80 x 6 mm,
# arm chords 100 x 100 x 8 mm. Nodes are named <level><corner>: levels 0 (z 0) to 4 (z 22), corners
# a (+x +y), b (-x +y), c (-x -y), d (+x -y); arm tips are arm_e (+x) and arm_w (-x). The sensor
# rides a climbing robot on the members. Each level's legs, struts and face bracing are written
# once for corner a (or face a-b) and turned a quarter at a time to the other three (`repeat:
# turn_deg`); this draws exactly the clouds of the member-by-member file it replaced.
name: pylon
ground:
  type: terrain
  size: [120, 120]
  cells: [120, 120]
  amplitude: 0.8
  wavelength: 30
  octaves: 3
  seed: 11
  bumps: [{at: [25, -18], height: 3.0, radius: 7}, {at: [-30, 20], height: -1.5, radius: 9}]
  reflectivity: 0.2
objects:
  - type: lattice
    class: structure
    position: [0, 0, -0.3]   # footings 0.3 m into the ground
    reflectivity: 0.4
    profile: {type: l_angle, size: [0.08, 0.08], thickness: 0.006}
    joints: false
    nodes:
      0a: [3, 3, 0]
      0b: [-3, 3, 0]
      0c: [-3, -3, 0]
      0d: [3, -3, 0]
      1a: [2.2, 2.2, 6]
      1b: [-2.2, 2.2, 6]
      1c: [-2.2, -2.2, 6]
      1d: [2.2, -2.2, 6]
      2a: [1.5, 1.5, 12]
      2b: [-1.5, 1.5, 12]
      2c: [-1.5, -1.5, 12]
      2d: [1.5, -1.5, 12]
      3a: [1, 1, 18]
      3b: [-1, 1, 18]
      3c: [-1, -1, 18]
      3d: [1, -1, 18]
      4a: [0.8, 0.8, 22]
      4b: [-0.8, 0.8, 22]
      4c: [-0.8, -0.8, 22]
      4d: [0.8, -0.8, 22]
      arm_e: [6, 0, 18]
      arm_w: [-6, 0, 18]
    members:
      # legs: corner a of each panel, turned to b, c and d (a quarter turn each)
      - {members: [{from: 0a, to: 1a, profile: &leg {type: l_angle, size: [0.12, 0.12], thickness: 0.01}}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 1a, to: 2a, profile: *leg}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 2a, to: 3a, profile: *leg}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 3a, to: 4a, profile: *leg}], repeat: {count: 4, turn_deg: 90}}
      # horizontal struts at every level above the ground: a-b, turned to b-c, c-d, d-a
      - {members: [{from: 1a, to: 1b}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 2a, to: 2b}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 3a, to: 3b}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 4a, to: 4b}], repeat: {count: 4, turn_deg: 90}}
      # X-bracing on each face of each panel: the a-b face, turned to the other three
      - {members: [{from: 0a, to: 1b}, {from: 0b, to: 1a}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 1a, to: 2b}, {from: 1b, to: 2a}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 2a, to: 3b}, {from: 2b, to: 3a}], repeat: {count: 4, turn_deg: 90}}
      - {members: [{from: 3a, to: 4b}, {from: 3b, to: 4a}], repeat: {count: 4, turn_deg: 90}}
      # cross-arm: lower chords from the 18 m nodes, upper ties from the 22 m nodes
      - {from: 3a, to: arm_e, profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}}
      - {from: 4a, to: arm_e, profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}}
      - {from: 3d, to: arm_e, profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}}
      - {from: 4d, to: arm_e, profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}}
      - {from: 3b, to: arm_w, profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}}
      - {from: 4b, to: arm_w, profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}}
      - {from: 3c, to: arm_w, profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}}
      - {from: 4c, to: arm_w, profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}}
  - type: trees
    species: {choice: [oak, pine]}
    count: {uniform: [4, 10]}
    distance: {uniform: [12, 45]}
    scale: [{uniform: [0.8, 1.4]}, {uniform: [0.8, 1.4]}, {uniform: [0.8, 1.8]}]
sensor:
  placement: on_structure
  mount_height: 0.3
  jitter: 0.05
  clearance: 0.05
