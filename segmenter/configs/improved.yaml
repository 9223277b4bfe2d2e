# Trellis "improved": the hybrid pipeline with its known failure modes removed by design
# (segmenter/README.md, "improved"): an area-weighted one-sided RANSAC that cannot prefer a layer
# of beams over the ground, a near-ground band sized by the ground's own roughness, and a ground
# flood that takes back terrain rising out of the band. Measured best on all three eval scenes
# (flat, rolling terrain, trees); improved_range_adaptive.yaml adds the range-adaptive density
# filter and the crown scatter test.
name: improved
implementation: fast          # reference (PCL classes) | fast (shared range-image neighbourhood)
coarse:
  enabled: true
  voxel_leaf: 0.05            # m, RANSAC input only
  distance: 0.5               # m, RANSAC inlier distance = near-ground half band
  iterations: 1000
  optimize_coefficients: true
  area_weighted: true         # rank planes by supporting surface area, not by sample count
  one_sided_score: true       # minus the area on the plane's minority side
  score_distance: 0.2         # m, scoring band (thinner than the paper's 1 m)
  adaptive_band: true         # near-ground half band = band_sigmas x robust sigma of the ground
  band_sigmas: 4
  min_band: 0.05              # m
fine:
  enabled: true
  normals_k: 30
  smoothness_deg: 10
  curvature_threshold: 1.0
  neighbours: 10
  min_cluster_size: 50
  max_cluster_size: 25000
  test: hybrid                # ratio | module | hybrid
  max_ratio: 0.4              # lambda1 / lambda2 (bar width 0.2 / band 0.5)
  max_module: 0.5             # m, largest extent along the principal axes
flood:
  enabled: true               # candidates smoothly connected to the ground band are ground
  max_slope_deg: 30           # terrain steeper than this relative to the plane stops the flood
  smoothness_deg: 10          # as region growing
  neighbours: 10
  normals_k: 30
density:
  enabled: true
  radius: 0.1                 # m
  min_neighbours: 5
  # range_adaptive stays off here: it is the right filter (README "improved", b), but the
  # generator's tree crowns are smooth closed meshes that nothing else rejects yet, and the fixed
  # radius's range gate is what removes them (trees 8-30 m away). See improved_range_adaptive.yaml.
  range_adaptive: false
