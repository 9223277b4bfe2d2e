# Pictures for scenes/README.md (trellis scene render, see the command in each file's comment).
# Vertical members going up (z 0 -> 1), seen from above (x right, y up): the same profiles at
# roll 0 (width along +x, depth along +y).
#   trellis scene render scenes/pictures/profiles_vertical.yaml --no-sensor --no-legend --color part --camera 2.4,0,60,2.4,0,0 --fov 1.7 --size 900x260 --out scenes/pictures/profiles_vertical.png
name: profiles_vertical
objects:
  - type: lattice
    members:
      - {from: [0.0, 0, 0], to: [0.0, 0, 1], profile: {type: box, size: [0.4, 0.3]}, part: 1}
      - {from: [0.8, 0, 0], to: [0.8, 0, 1], profile: {type: hollow_box, size: [0.4, 0.3], thickness: 0.05}, part: 2}
      - {from: [1.6, 0, 0], to: [1.6, 0, 1], profile: {type: i_beam, size: [0.4, 0.3], thickness: 0.05}, part: 3}
      - {from: [2.4, 0, 0], to: [2.4, 0, 1], profile: {type: l_angle, size: [0.4, 0.3], thickness: 0.05}, part: 4}
      - {from: [3.2, 0, 0], to: [3.2, 0, 1], profile: {type: flat_bar, size: [0.4, 0.1]}, part: 5}
      - {from: [4.0, 0, 0], to: [4.0, 0, 1], profile: {type: round_tube, size: [0.4, 0.4], thickness: 0.05}, part: 6}
      - {from: [4.8, 0, 0], to: [4.8, 0, 1], profile: {type: round_bar, size: [0.4, 0.4]}, part: 7}
sensor: {region: {min: [50, 50, 50], max: [50, 50, 50]}}
