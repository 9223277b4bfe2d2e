# Pictures for scenes/README.md (trellis scene render, see the command in each file's comment).
# Level members along +x, seen from their `to` end (x = 0): left to right box, hollow_box, i_beam,
# l_angle, flat_bar, round_tube, round_bar, all at roll 0 (width 0.4 along +y, depth 0.3 up).
#   trellis scene render scenes/pictures/profiles.yaml --no-sensor --no-legend --color part --camera 60,2.4,0,0,2.4,0 --fov 1.7 --size 900x260 --out scenes/pictures/profiles.png
name: profiles
objects:
  - type: lattice
    members:
      - {from: [-1, 0.0, 0], to: [0, 0.0, 0], profile: {type: box, size: [0.4, 0.3]}, roll_deg: 0, part: 1}
      - {from: [-1, 0.8, 0], to: [0, 0.8, 0], profile: {type: hollow_box, size: [0.4, 0.3], thickness: 0.05}, roll_deg: 0, part: 2}
      - {from: [-1, 1.6, 0], to: [0, 1.6, 0], profile: {type: i_beam, size: [0.4, 0.3], thickness: 0.05}, roll_deg: 0, part: 3}
      - {from: [-1, 2.4, 0], to: [0, 2.4, 0], profile: {type: l_angle, size: [0.4, 0.3], thickness: 0.05}, roll_deg: 0, part: 4}
      - {from: [-1, 3.2, 0], to: [0, 3.2, 0], profile: {type: flat_bar, size: [0.4, 0.1]}, roll_deg: 0, part: 5}
      - {from: [-1, 4.0, 0], to: [0, 4.0, 0], profile: {type: round_tube, size: [0.4, 0.4], thickness: 0.05}, roll_deg: 0, part: 6}
      - {from: [-1, 4.8, 0], to: [0, 4.8, 0], profile: {type: round_bar, size: [0.4, 0.4]}, roll_deg: 0, part: 7}
sensor: {region: {min: [50, 50, 50], max: [50, 50, 50]}}
