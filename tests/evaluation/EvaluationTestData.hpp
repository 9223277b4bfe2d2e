#pragma once
// Crafted truth/prediction folders for the evaluator's tests: a small synthetic organized scan
// (ground, four bars, a tree crown) with deterministic, per-cloud varying prediction errors.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "TempFolder.hpp"
#include "trellis/core/Point.hpp"  // first: it sets PCL_NO_PRECOMPILE for the custom point type
#include "trellis/io/PredictionFolder.hpp"
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

namespace trellis::testdata {

namespace fs = std::filesystem;

inline fs::path freshDir(const std::string& name) { return trellis::test::uniqueTempFolder("eval-" + name); }

// One synthetic OS1-like scan: rows x cols, row 0 the top beam.
struct SyntheticScan {
  std::uint32_t width = 0, height = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint32_t> classes;     // SemanticClass ids
  std::vector<std::uint32_t> predicted;   // 1 = structure
};

inline SyntheticScan makeScan(std::uint32_t height, std::uint32_t width, int cloudIndex) {
  SyntheticScan scan;
  scan.width = width;
  scan.height = height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double bars[4][2] = {{5, 0}, {0, 7}, {-6, -6}, {10, 10}};
  const double tree[3] = {-8, 6, 1};
  for (std::uint32_t row = 0; row < height; ++row) {
    const double elevation = (15.0 - 40.0 * row / (height - 1)) * M_PI / 180.0;
    for (std::uint32_t col = 0; col < width; ++col) {
      const double azimuth = 2.0 * M_PI * col / width;
      const Eigen::Vector3d d(std::cos(azimuth) * std::cos(elevation), std::sin(azimuth) * std::cos(elevation),
                              std::sin(elevation));
      double best = d.z() < 0 ? -2.0 / d.z() : 1e9;
      std::uint32_t cls = 1;  // ground
      for (const auto& bar : bars) {  // vertical cylinders r = 0.3 m, z in [-2, 3]
        const double a = d.x() * d.x() + d.y() * d.y(), b = -2 * (d.x() * bar[0] + d.y() * bar[1]);
        const double c = bar[0] * bar[0] + bar[1] * bar[1] - 0.09, disc = b * b - 4 * a * c;
        if (disc < 0) continue;
        const double t = (-b - std::sqrt(disc)) / (2 * a);
        if (t > 0 && t < best && std::abs(t * d.z()) < 3) best = t, cls = 2;
      }
      {  // tree crown: sphere r = 2
        const Eigen::Vector3d centre(tree[0], tree[1], tree[2]);
        const double b = d.dot(centre), disc = b * b - centre.squaredNorm() + 4.0;
        if (disc >= 0 && b - std::sqrt(disc) > 0 && b - std::sqrt(disc) < best) best = b - std::sqrt(disc), cls = 4;
      }
      if (best > 30) {
        scan.points.emplace_back(nan, nan, nan);
        scan.classes.push_back(0);
        scan.predicted.push_back(0);
        continue;
      }
      scan.points.push_back((d * best).cast<float>());
      scan.classes.push_back(cls);
      // Errors that vary by cloud: missed bar rows, tree crown and near-bar ground taken as structure.
      bool said = cls == 2;
      if (cls == 2 && (row + static_cast<std::uint32_t>(cloudIndex)) % 5 == 0) said = false;
      if (cls == 4 && (col % 4) < static_cast<std::uint32_t>(cloudIndex % 4)) said = true;
      if (cls == 1 && best < 6 && col % 7 == 0) said = true;
      scan.predicted.push_back(said ? 1 : 0);
    }
  }
  return scan;
}

inline void writeTruth(const fs::path& path, const SyntheticScan& scan) {
  Cloud cloud;
  cloud.width = scan.width;
  cloud.height = scan.height;
  cloud.is_dense = false;
  cloud.points.resize(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    OusterPoint& p = cloud.points[i];
    p.x = scan.points[i].x(), p.y = scan.points[i].y(), p.z = scan.points[i].z();
    p.label = scan.classes[i];
    p.instance = scan.classes[i] == 2 ? 1 : 0;
    p.ring = static_cast<std::uint16_t>(i / scan.width);
  }
  fs::create_directories(path.parent_path());
  pcl::io::savePCDFileBinary(path.string(), cloud);
}

inline void writePrediction(const fs::path& path, const SyntheticScan& scan) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  cloud.width = scan.width;
  cloud.height = scan.height;
  cloud.is_dense = false;
  cloud.points.resize(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    cloud.points[i].x = scan.points[i].x(), cloud.points[i].y = scan.points[i].y();
    cloud.points[i].z = scan.points[i].z();
    cloud.points[i].label = scan.predicted[i];
  }
  fs::create_directories(path.parent_path());
  pcl::io::savePCDFileBinary(path.string(), cloud);
}

inline std::string cloudName(int i) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d", i);
  return name;
}

// truth/clouds/NNNNNN.pcd, pred/clouds/NNNNNN.pcd, pred/timings.csv, pred/segment.yaml.
struct CraftedDataset {
  fs::path root, truth, pred;
};

inline CraftedDataset writeDataset(const std::string& name, int clouds, std::uint32_t height = 32,
                                   std::uint32_t width = 256) {
  CraftedDataset d;
  d.root = freshDir(name);
  d.truth = d.root / "truth";
  d.pred = d.root / "pred";
  std::ofstream timings;
  fs::create_directories(d.pred);
  timings.open(d.pred / "timings.csv");
  timings << "cloud,stage,ms\n";
  for (int i = 0; i < clouds; ++i) {
    const SyntheticScan scan = makeScan(height, width, i);
    writeTruth(d.truth / "clouds" / (cloudName(i) + ".pcd"), scan);
    writePrediction(d.pred / "clouds" / (cloudName(i) + ".pcd"), scan);
    timings << cloudName(i) << ",voxel," << 2 + i % 3 << "\n"
            << cloudName(i) << ",normals," << 20 + 2 * i << "\n"
            << cloudName(i) << ",total," << 40 + 5 * i << "\n";
  }
  // As `trellis segment` writes it: a segmenter config, which names no separate variant.
  writeSegmentYaml(d.pred, "name: hybrid\nimplementation: fast\ncoarse:\n  voxel_leaf: 0.05\n");
  return d;
}

}  // namespace trellis::testdata
