# A 12 m tower-crane mast section of L-angles standing on sloped terrain, as in issue 11: square,
# 1.6 m wide, 8 panels of zig-zag bracing with struts; every leg reaches the local ground
# (on_ground + feet: extend) whatever the slope and the drawn yaw. Trees stand 10-30 m around it,
# never within 2 m of it. The sensor rides a climbing robot on the legs, gravity-upright.
name: crane_mast
ground:
  type: terrain
  size: [80, 80]
  cells: [160, 160]
  slope: [0.12, 0.04]
  amplitude: 0.4
  wavelength: 25
  seed: 7
objects:
  - type: mast
    name: mast
    section: square
    base_width: 1.6
    height: 12
    panels: 8
    bracing: zigzag
    leg_profile: {type: l_angle, size: [0.12, 0.12], thickness: 0.01}
    brace_profile: {type: l_angle, size: [0.07, 0.07], thickness: 0.006}
    rotation_deg: [0, 0, {uniform: [0, 90]}]
    on_ground: true
    feet: extend
  - type: trees
    species: {choice: [oak, pine]}
    count: {uniform: [4, 8]}
    around: mast
    distance: {uniform: [10, 30]}
    keep_out: [mast]
    keep_out_margin: 2
sensor:
  placement: on_structure
  members: {objects: [mast], roles: [leg]}
  orientation: upright
  mount_height: 0.3
  clearance: 0.05
