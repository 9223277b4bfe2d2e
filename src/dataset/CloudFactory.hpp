#pragma once
// Makes cloud i of a dataset: draws the scene template for (seed, i), places it in the Embree
// scene of the calling worker (shared meshes stay built), and scans it. Safe to call from several
// workers at once, each with its own worker slot.
#include <cstdint>
#include <memory>
#include <vector>

#include "trellis/dataset/DatasetRun.hpp"
#include "trellis/raycast/Scanner.hpp"
#include "trellis/scene/SceneTemplate.hpp"

namespace trellis {

class CloudFactory {
 public:
  CloudFactory(const SceneTemplate& scene, const Scanner& scanner, const ScanOptions& options,
               std::uint64_t seed, std::size_t workers);
  CloudProduct make(std::uint64_t index, std::size_t worker);

 private:
  const SceneTemplate& scene_;
  const Scanner& scanner_;
  ScanOptions options_;
  std::uint64_t seed_;
  bool static_;
  std::vector<std::unique_ptr<EmbreeScene>> embree_;  // per worker: a draw replaces its content
};

// The drawn values as the manifest records them ({"objects[0].count": 20, ...}).
std::vector<DrawRecord> drawRecords(const std::vector<DrawnValue>& values);

}  // namespace trellis
