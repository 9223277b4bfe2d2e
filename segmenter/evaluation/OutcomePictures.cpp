#include "trellis/segmenter/evaluation/OutcomePictures.hpp"

namespace trellis::eval {

namespace {
// Light, so that the dark-red false negatives stand out in the sky of a range image too.
constexpr Rgb kNoReturnPixel{236, 236, 236};
}  // namespace

Rgb outcomeColour(Outcome o) {
  switch (o) {
    case Outcome::kTruePositive: return {26, 152, 80};    // green
    case Outcome::kTrueNegative: return {150, 150, 150};  // grey
    case Outcome::kFalsePositive: return {235, 30, 30};   // bright red
    case Outcome::kFalseNegative: return {140, 0, 50};    // dark crimson
    case Outcome::kNoReturn: break;
  }
  return kNoReturnPixel;
}

RgbImage birdsEyeImage(const std::vector<Eigen::Vector3f>& points, const std::vector<Outcome>& outcomes,
                       std::uint32_t sizePx, double ringStep) {
  // Painter's order: errors last so that a few misclassified points are never hidden by the many
  // correct ones beneath or above them. Everything but the (many) true negatives gets 2 x 2 pixels
  // so that thin structure stays visible at this scale.
  const Outcome order[] = {Outcome::kTrueNegative, Outcome::kTruePositive, Outcome::kFalseNegative,
                           Outcome::kFalsePositive};
  std::vector<PointLayer> layers;
  for (const Outcome o : order) layers.push_back({outcomeColour(o), o == Outcome::kTrueNegative ? 1 : 2});
  std::vector<std::uint8_t> layerOf(outcomes.size(), 255);
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    for (std::uint8_t k = 0; k < 4; ++k)
      if (outcomes[i] == order[k]) layerOf[i] = k;
  return trellis::birdsEyeImage(points, layerOf, layers, sizePx, ringStep);
}

RgbImage rangeImage(std::uint32_t width, std::uint32_t height, const std::vector<Outcome>& outcomes,
                    std::uint32_t rowRepeat) {
  std::vector<Rgb> colours(outcomes.size());
  for (std::size_t i = 0; i < outcomes.size(); ++i) colours[i] = outcomeColour(outcomes[i]);
  return trellis::rangeImage(width, height, colours, rowRepeat);
}

}  // namespace trellis::eval
