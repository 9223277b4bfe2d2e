#pragma once
// The height of a mesh used as ground, sampled once on a grid (the highest surface over each cell
// centre), so "is the sensor above the ground here?" stays a lookup for any terrain mesh.
#include <vector>

#include "trellis/scene/Scene.hpp"

namespace trellis {

class HeightGrid {
 public:
  HeightGrid(const MeshGroup& mesh, double cell);
  // Highest surface over the nearest cell centre; outside the mesh (or over holes) the mesh's
  // lowest point, so sensors there are still kept above it.
  double operator()(double x, double y) const;
  // Bilinear between the four nearest cell centres (exact on planes), for objects resting on the
  // mesh; nearest-cell where a neighbour is outside or over a hole.
  double interpolated(double x, double y) const;

 private:
  double cell_ = 1;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int nx_ = 0, ny_ = 0;
  double lowest_ = 0;
  std::vector<float> heights_;
  double at(int i, int j) const;  // NaN outside or over a hole
};

}  // namespace trellis
