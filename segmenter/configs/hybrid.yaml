# ICINCO 2023 "hybrid": coarse RANSAC split, region growing on the near-ground band, clusters kept
# when both PCA tests pass, density filter last. Paper Table 1: P 0.9922 R 0.9643 F1 0.9775.
name: hybrid
implementation: fast          # reference (PCL classes) | fast (shared range-image neighbourhood)
coarse:
  enabled: true
  voxel_leaf: 0.05            # m, RANSAC input only
  distance: 0.5               # m, RANSAC inlier distance = near-ground half band
  iterations: 1000
  optimize_coefficients: true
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
density:
  enabled: true
  radius: 0.1                 # m
  min_neighbours: 5
fast:
  exact_neighbours: true      # the fine stage's neighbours are PCL's exact k nearest (the default), so
                              # fast labels what reference does; false: the window's first k, faster
  pcl_ground: true            # the coarse split by PCL's VoxelGrid + SACSegmentation, as reference: the same
                              # plane in both implementations; false: Trellis's own, ~7 ms faster
