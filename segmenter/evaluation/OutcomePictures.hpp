#pragma once
// Pictures of one cloud coloured by outcome: errors in red shades so they stand out, TP green,
// TN grey. A bird's-eye (top-down x-y) view for any cloud, a range image for organized scans.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trellis/picture/RgbImage.hpp"
#include "trellis/segmenter/evaluation/Evaluation.hpp"
#include "trellis/segmenter/evaluation/Metrics.hpp"

namespace trellis::eval {

using trellis::encodePng;
using trellis::cssColour;
using trellis::Rgb;
using trellis::RgbImage;

// The palette shared by the pictures and the report's legend.
Rgb outcomeColour(Outcome o);

// Top-down view centred on the sensor, +x to the right, +y up, with faint rings every ringStep m.
// The half-extent covers 99 % of the returns, rounded up to ringStep.
RgbImage birdsEyeImage(const std::vector<Eigen::Vector3f>& points, const std::vector<Outcome>& outcomes,
                       std::uint32_t sizePx = 800, double ringStep = 5.0);

// One pixel per (row, column) of an organized scan, each row repeated rowRepeat times; 0 picks a
// repeat that keeps the picture about 4:1 wide (an OS1's 360 x 45 degrees at 512 x 128 pixels is
// already twice as tall per degree as it is wide, so 512 columns get no repeat, 2048 get 4).
RgbImage rangeImage(std::uint32_t width, std::uint32_t height, const std::vector<Outcome>& outcomes,
                    std::uint32_t rowRepeat = 0);

// The report's pictures of a sample cloud, each with its key drawn in: the bird's-eye view and
// the range image by outcome (the bird's-eye in world axes when the truth's manifest gives the
// pose), and truth beside prediction in the class colours (picture/ClassColours.hpp).
RgbImage keyedBirdsEyeImage(const SampleCloud& sample);
RgbImage keyedRangeImage(const SampleCloud& sample);
RgbImage truthAndPredictionImage(const SampleCloud& sample);

}  // namespace trellis::eval
