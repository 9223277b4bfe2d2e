#pragma once
// pcl::VoxelGrid's output (one centroid per occupied leaf) from a flat open-addressing hash table:
// one pass, no sort, no per-point allocation.
#include <vector>

#include <Eigen/Core>

namespace trellis::segmenter {

// Centroids of points[ids[..]] per cubic leaf of side `leaf` (order unspecified).
void voxelCentroids(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& ids,
                    float leaf, std::vector<Eigen::Vector3f>& centroids);

}  // namespace trellis::segmenter
