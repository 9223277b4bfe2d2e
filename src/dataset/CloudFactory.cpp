#include "trellis/dataset/CloudFactory.hpp"

namespace trellis {

std::vector<DrawRecord> drawRecords(const std::vector<DrawnValue>& values) {
  std::vector<DrawRecord> records;
  records.reserve(values.size());
  for (const DrawnValue& v : values) records.push_back({v.name, v.number, v.text});
  return records;
}

CloudFactory::CloudFactory(const SceneTemplate& scene, const Scanner& scanner, const ScanOptions& options,
                           std::uint64_t seed, std::size_t workers)
    : scene_(scene), scanner_(scanner), options_(options), seed_(seed), static_(scene.isStatic()),
      embree_(std::max<std::size_t>(1, workers)) {}

CloudProduct CloudFactory::make(std::uint64_t index, std::size_t worker) {
  const DrawnScene drawn = scene_.draw(seed_, index, !static_);
  std::unique_ptr<EmbreeScene>& embree = embree_[worker];
  if (!embree)
    embree = std::make_unique<EmbreeScene>(drawn.scene);
  else if (!static_)
    embree->update(drawn.scene);
  CloudProduct product;
  ScanReturns returns = scanner_.scanReturns(*embree, drawn.sensorPose, seed_, index, options_);
  product.cloud = std::move(returns.first);
  product.secondCloud = std::move(returns.second);
  // The manifest's pose maps the cloud's own frame to the world (README, "Pose"): with
  // --frame lidar that is the lidar frame, not the sensor frame the scene placed.
  product.sensorPose = options_.frame == PointFrame::kLidar ? drawn.sensorPose * scanner_.spec().lidarToSensor
                                                             : drawn.sensorPose;
  product.draws = drawRecords(drawn.values);
  product.ambiguousInstances = drawn.ambiguousInstances;
  return product;
}

}  // namespace trellis
