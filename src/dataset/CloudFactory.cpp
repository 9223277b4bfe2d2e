#include "dataset/CloudFactory.hpp"

#include <cstdio>

namespace trellis {

namespace {
std::string quoted(const std::string& text) {
  std::string json = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') json += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;  // names and choices never hold control chars
    json += c;
  }
  return json + "\"";
}
}  // namespace

std::string drawnValuesJson(const std::vector<DrawnValue>& values) {
  std::string json = "{";
  for (std::size_t i = 0; i < values.size(); ++i) {
    json += (i ? ", " : "") + quoted(values[i].name) + ": ";
    if (!values[i].text.empty()) {
      json += quoted(values[i].text);
    } else {
      char number[32];
      std::snprintf(number, sizeof number, "%.9g", values[i].number == 0 ? 0.0 : values[i].number);
      json += number;
    }
  }
  return json + "}";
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
  product.cloud = scanner_.scan(*embree, drawn.sensorPose, seed_, index, options_);
  product.sensorPose = drawn.sensorPose;
  product.drawsJson = drawnValuesJson(drawn.values);
  return product;
}

}  // namespace trellis
