#include "trellis/dataset/Previews.hpp"

#include <array>
#include <cmath>

#include "trellis/dataset/DatasetSensor.hpp"
#include "trellis/picture/Legend.hpp"

namespace trellis {

namespace {

std::vector<LegendEntry> classesPresent(const Cloud& cloud) {
  std::array<bool, kClassCount> present{};
  for (const auto& p : cloud.points)
    if (std::isfinite(p.x) && p.label < kClassCount) present[p.label] = true;
  return classLegend(present);
}

}  // namespace

RgbImage classRangeImage(const Cloud& cloud, const ScanPixels& pixels) {
  const bool organized = cloud.height > 1;
  const std::uint32_t width = organized ? cloud.width : static_cast<std::uint32_t>(pixels.columns());
  const std::uint32_t height = organized ? cloud.height : static_cast<std::uint32_t>(pixels.rows());
  std::vector<Rgb> colours(static_cast<std::size_t>(width) * height, classColour(SemanticClass::kNone));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!std::isfinite(cloud[i].x)) continue;
    const auto [row, column] = pixels.of(cloud, i);
    if (row < height && column < width) colours[static_cast<std::size_t>(row) * width + column] = classColour(cloud[i].label);
  }
  std::vector<LegendEntry> key = classesPresent(cloud);
  key.push_back({classColour(SemanticClass::kNone), "no return"});
  return withCaption(rangeImage(width, height, colours), key,
                     std::to_string(height) + " beams (top first) x " + std::to_string(width) + " columns" +
                         (organized ? "" : ", from ring and t"));
}

RgbImage classBirdsEyeImage(const Cloud& cloud, const Pose& worldFromCloud, std::uint32_t sizePx) {
  const ClassLayers classes = classLayers();
  // World axes around the sensor: only the rotation, so the sensor stays at the centre.
  const Eigen::Matrix3f rotation = worldFromCloud.linear().cast<float>();
  std::vector<Eigen::Vector3f> points(cloud.size());
  std::vector<std::uint8_t> layerOf(cloud.size(), 255);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    points[i] = rotation * cloud[i].getVector3fMap();
    if (std::isfinite(cloud[i].x) && cloud[i].label < kClassCount) layerOf[i] = classes.layerOfClass[cloud[i].label];
  }
  RgbImage image = birdsEyeImage(points, layerOf, classes.layers, sizePx, 5.0);
  drawLegend(image, 6, 6, classesPresent(cloud));
  return withCaption(image, {}, "top-down in world axes, x right, y up, sensor at the cross, rings every 5 m");
}

PreviewMaker::PreviewMaker(const DatasetInfo& dataset)
    : pixels_(recordedSensor(dataset), dataset.columnOrder == "destaggered") {}

std::vector<std::pair<std::string, RgbImage>> PreviewMaker::pictures(const std::string& stem, const Cloud& cloud,
                                                                     const Pose& worldFromCloud) const {
  return {{"previews/" + stem + "-range.png", classRangeImage(cloud, pixels_)},
          {"previews/" + stem + "-bev.png", classBirdsEyeImage(cloud, worldFromCloud)}};
}

}  // namespace trellis
