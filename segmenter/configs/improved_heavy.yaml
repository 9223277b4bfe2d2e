# Trellis "improved" for lattices of members heavier than 0.4 m (0.4-0.6 m sections): the same
# stages as improved.yaml with the one physical constant that depends on the structure, the
# widest member section, raised from 0.4 m to 0.6 m. 0.3-0.4 m sections (industrial frames, pipe
# racks, heavy towers) no longer need it: improved.yaml takes a box seen across its corner by the
# two faces it shows. On light lattices beside trees this keeps more tree parts (0.4-0.6 m trunks
# are member-wide here) (segmenter/README.md, "Heavy members"). Gaps in a line
# (objects.bridge_gaps, on in improved.yaml) are off here: not measured with it.
name: improved_heavy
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
  min_band: 0.05              # m
  reject_lattice_planes: true # a plane whose band passes as a lattice is a face, not the ground:
  plane_attempts: 3           #   drop its inliers and fit again, up to 3 planes
fine:
  enabled: false              # the feet stage does its job (see above)
flood:
  enabled: true               # candidates smoothly connected to the ground band are ground
  max_slope_deg: 30           # terrain steeper than this relative to the plane stops the flood
  smoothness_deg: 10          # as region growing
  neighbours: 10
  normals_k: 30
objects:
  enabled: true
  max_member_width: 0.6       # m: widest member section (corner runs up to 0.85 m)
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
