# Trellis "improved_range_adaptive": improved.yaml plus (b) a density radius that follows the
# scan's spacing (no 8 m range gate) and (c) the crown scatter test. Best on tree-less scenes;
# on eval_reticular_trees the smooth procedural crowns survive (README "improved").
# Base: the hybrid pipeline with its known failure modes removed by design
# (segmenter/README.md, "improved"): an area-weighted one-sided RANSAC that cannot prefer a layer
# of beams over the ground, a near-ground band sized by the ground's own roughness, and a density
# filter whose radius follows the scan's spacing so it no longer acts as an 8 m range gate, a
# ground flood that takes back terrain rising out of the band, and a shape test that drops objects
# made of volumetric scatter (tree crowns) instead of faces.
name: improved_range_adaptive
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
shape:
  enabled: true               # drop connected objects that are mostly volumetric scatter (crowns)
  neighbours: 16
  max_scatter: 0.3            # lambda0/lambda2; a bar edge (L of two faces) reaches 0.25, foliage ~1
  max_scattered_fraction: 0.5
density:
  enabled: true
  radius: 0.1                 # m
  min_neighbours: 5
  range_adaptive: true        # radius = max(radius, range_factor x range x column spacing)
  range_factor: 2.5
  columns: 0                  # 0 = the cloud's width (512 for dense clouds)
