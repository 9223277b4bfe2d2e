# Pictures for scenes/README.md (trellis scene render, see the command in each file's comment).
# An unequal L-angle (width 0.4 along the section's y, depth 0.3 along z) on level members along +x,
# seen from their `to` end: roll_deg 0, 45, 90, 180 left to right; positive roll turns the section
# counter-clockwise in this view.
#   trellis scene render scenes/pictures/l_angle_roll.yaml --no-sensor --no-legend --color part --camera 60,1.2,0,0,1.2,0 --fov 1.3 --size 700x260 --out scenes/pictures/l_angle_roll.png
name: l_angle_roll
objects:
  - type: lattice
    profile: {type: l_angle, size: [0.4, 0.3], thickness: 0.05}
    members:
      - {from: [-1, 0, 0], to: [0, 0, 0], roll_deg: 0, part: 1}
      - {from: [-1, 0.8, 0], to: [0, 0.8, 0], roll_deg: 45, part: 2}
      - {from: [-1, 1.6, 0], to: [0, 1.6, 0], roll_deg: 90, part: 3}
      - {from: [-1, 2.4, 0], to: [0, 2.4, 0], roll_deg: 180, part: 4}
sensor: {region: {min: [50, 50, 50], max: [50, 50, 50]}}
