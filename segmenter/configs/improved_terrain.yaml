# Trellis "improved_terrain": improved.yaml with the ground taken as a local surface instead of
# one plane's band (segmenter/README.md, rule 4 and "Not done"): the split's band from the ground's
# LOCAL roughness (rolling terrain is smooth locally, so a girder lying on it leaves the band), a
# flood that takes a candidate lying on its neighbour's local plane (not a member lying on the
# ground), and the ground as a surface over 1 m cells that takes terrain seen through a lattice.
# Better on rolling / rough / sloped terrain and members lying on the ground (girder_pratt,
# spaceframe_thin, mast_square_x, footbridge_warren, pylon, transmission_tower), worse on
# mast_triangular_warren and terrain_reticular (segmenter/README.md, "Not done"): not the default
# yet. Gaps in a line (objects.bridge_gaps, on in improved.yaml) are off here: not measured with it.
name: improved_terrain
implementation: fast          # reference (PCL classes) | fast (shared range-image neighbourhood)
coarse:
  enabled: true
  voxel_leaf: 0.05            # m, RANSAC input only
  distance: 0.5               # m, RANSAC inlier distance = widest near-ground half band
  iterations: 1000
  optimize_coefficients: true
  area_weighted: true         # rank planes by supporting surface area, not by sample count
  one_sided_score: true       # minus the area on the plane's minority side
  score_distance: 0.2         # m, scoring band (thinner than the paper's 1 m)
  score_samples: 2048         # hypotheses scored on this many random voxels; the winner is refined on all
  adaptive_band: true         # near-ground half band = band_sigmas x robust sigma of the ground
  band_sigmas: 4
  min_band: 0.03              # m: four range-noise sigmas of an OS1-class lidar (8 mm): flat ground seen head-on
  local_band: true            # the split's band from the ground's local roughness (rolling terrain
                              #   is smooth locally): members lying on the ground leave it
  reject_lattice_planes: true # a plane whose band passes as a lattice is a face, not the ground:
  plane_attempts: 3           #   drop its inliers and fit again, up to 3 planes
fine:
  enabled: false              # the feet stage does its job (see above)
flood:
  enabled: true               # candidates smoothly connected to the ground band are ground
  max_slope_deg: 30           # terrain steeper than this relative to the plane stops the flood
  smoothness_deg: 10          # as region growing (not used with on_surface)
  neighbours: 10
  normals_k: 30
  on_surface: true            # a flooded point lies within the band of its neighbour's local plane
  ground_cell: 1.0            # m: the ground as a surface over 1 m cells takes terrain seen through
  surface_sigmas: 4           #   the lattice (within 4 sigma of the surface's fit error)...
  surface_max_slope_deg: 45   #   ...closer to horizontal than to vertical
objects:
  enabled: true
  max_member_width: 0.4       # m: a 0.2 m box member seen across its diagonal (0.28 m) plus a pixel;
                              #   0.6 for lattices of 0.3-0.4 m members (segmenter/README.md)
  min_slender_fraction: 0.5   # an object is structure when at least half of its points are slender
  reject_lone_members: true   # ...and it is more than one straight member (not a post, wire, person)
  bridge_gaps: false          # off: gaps in a line (improved.yaml) are not measured with this config
  link_pixels: 3              # neighbouring pixels are one surface within 3 pixel footprints...
  min_link: 0.1               # m ...or this
  join_distance: 0.3          # m: pieces of one object split by an occluder are joined in 3D
  columns: 512                # dense clouds only: the grid they are projected onto (OS1-128)
  rows: 128
  vertical_fov_deg: 45
feet:
  enabled: true
  min_steep_deg: 45           # band points on surfaces closer to vertical than to horizontal join
  smoothness_deg: 30          # normal within this of the point grown from
  reach: 0.3                  # m: grown from structure up to this far above the band
  neighbours: 10
  normals_k: 10               # small, so a face's normal 2 cm above the ground is its own
density:
  enabled: false
