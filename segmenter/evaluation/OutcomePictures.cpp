#include "trellis/segmenter/evaluation/OutcomePictures.hpp"

#include <array>

#include "trellis/picture/ClassColours.hpp"
#include "trellis/picture/Legend.hpp"

namespace trellis::eval {

namespace {
// Light, so that the dark-red false negatives stand out in the sky of a range image too.
constexpr Rgb kNoReturnPixel{236, 236, 236};
constexpr Rgb kPredictedNegative{170, 170, 170};
constexpr std::uint32_t kPanelPx = 480;

std::vector<LegendEntry> outcomeKey(bool withNoReturn) {
  std::vector<LegendEntry> key = {{outcomeColour(Outcome::kTruePositive), "TP"},
                                  {outcomeColour(Outcome::kTrueNegative), "TN"},
                                  {outcomeColour(Outcome::kFalsePositive), "FP"},
                                  {outcomeColour(Outcome::kFalseNegative), "FN"}};
  if (withNoReturn) key.push_back({kNoReturnPixel, "no return"});
  return key;
}

std::string axesNote(const SampleCloud& sample) {
  return std::string("top-down, ") + (sample.worldAxes ? "world" : "sensor") +
         " x right, y up, sensor at the cross, rings every 5 m";
}

std::vector<Eigen::Vector3f> turnedPoints(const SampleCloud& sample) {
  const Eigen::Matrix3f rotation = sample.worldRotation.cast<float>();
  std::vector<Eigen::Vector3f> points(sample.points.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = rotation * sample.points[i];
  return points;
}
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

RgbImage keyedBirdsEyeImage(const SampleCloud& sample) {
  return withCaption(birdsEyeImage(turnedPoints(sample), sample.outcomes), outcomeKey(false), axesNote(sample));
}

RgbImage keyedRangeImage(const SampleCloud& sample) {
  return withCaption(rangeImage(sample.width, sample.height, sample.outcomes), outcomeKey(true),
                     std::to_string(sample.height) + " beams (top first) x " + std::to_string(sample.width) +
                         " columns");
}

RgbImage truthAndPredictionImage(const SampleCloud& sample) {
  // Truth: one layer per class, structure last; prediction: predicted structure over the rest.
  const ClassLayers truthLayers = classLayers();
  const std::vector<PointLayer> predictionLayers = {{kPredictedNegative, 1},
                                                    {classColour(SemanticClass::kStructure), 2}};
  std::vector<std::uint8_t> truthLayer(sample.points.size(), 255), predictionLayer(sample.points.size(), 255);
  std::array<bool, kClassCount> present{};
  for (std::size_t i = 0; i < sample.points.size(); ++i) {
    const Outcome o = sample.outcomes[i];
    if (o == Outcome::kNoReturn) continue;
    const std::uint32_t c = i < sample.truthClasses.size() ? sample.truthClasses[i] : 0;
    if (c < kClassCount) {
      truthLayer[i] = truthLayers.layerOfClass[c];
      present[c] = true;
    }
    predictionLayer[i] = o == Outcome::kTruePositive || o == Outcome::kFalsePositive ? 1 : 0;
  }
  const std::vector<Eigen::Vector3f> points = turnedPoints(sample);
  RgbImage truth = trellis::birdsEyeImage(points, truthLayer, truthLayers.layers, kPanelPx, 5.0);
  RgbImage prediction = trellis::birdsEyeImage(points, predictionLayer, predictionLayers, kPanelPx, 5.0);
  drawLegend(truth, 6, 6, classLegend(present));
  drawLegend(prediction, 6, 6, {{classColour(SemanticClass::kStructure), "predicted structure"},
                                {kPredictedNegative, "predicted not"}});
  return withCaption(sideBySide(truth, prediction), {}, "truth (left) and prediction (right), " + axesNote(sample));
}

}  // namespace trellis::eval
