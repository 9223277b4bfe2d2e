# Trellis "improved": the paper's coarse stage with its failure modes removed by design
# (segmenter/README.md, "improved"):
#   coarse  - an area-weighted, one-sided RANSAC that cannot prefer a layer of beams over the
#             ground, a check that the plane is ground and not a face of the lattice (the ground
#             may be out of view), and a near-ground band sized by the ground's own roughness;
#   flood   - terrain rising out of the band, smoothly connected to it, is ground;
#   objects - only objects built of slender members are structure (tree crowns, thick trunks and
#             hillsides are not);
#   feet    - structure reaches down into the band over steep surfaces (post feet, bars lying on
#             the ground), which replaces the fine stage's 50-point, 0.5 m clusters;
#   no density filter: at 512 columns its 0.1 m radius is a range gate near 8 m, and what it was
#             for (isolated clutter) the object test already rejects.
name: improved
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
  max_member_width: 0.4       # m: widest member section (0.03-0.4 m members); runs up to sqrt(2) x
                              #   this count when they show a box's corner (segmenter/README.md, 5)
  min_slender_fraction: 0.5   # an object is structure when at least half of its points are slender
  reject_lone_members: true   # ...and it is more than one straight member (not a post, wire, person)
  bridge_gaps: true           # a line's pieces either side of an occluder or a one-pixel crack, on one
                              #   line, are one run (a deck seen through rails, boards; README, 5)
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
