#pragma once
// Quick-look pictures of a labelled cloud in the class colours (picture/ClassColours.hpp), each
// with its key: the range image, one pixel per beam and column (a dense cloud's returns placed on
// the sensor's grid by ScanPixels), and a bird's-eye view in world axes (the cloud's pose turns
// it, so a tilted sensor still sees flat ground flat), centred on the sensor, rings labelled.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "trellis/core/Point.hpp"
#include "trellis/core/Types.hpp"
#include "trellis/dataset/ScanPixels.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/picture/ClassColours.hpp"
#include "trellis/picture/RgbImage.hpp"

namespace trellis {

RgbImage classRangeImage(const Cloud& cloud, const ScanPixels& pixels);
// Top-down, structure painted last so thin members stay visible over the ground.
RgbImage classBirdsEyeImage(const Cloud& cloud, const Pose& worldFromCloud, std::uint32_t sizePx = 600);

// The previews of one dataset's clouds: previews/NNNNNN-range.png and NNNNNN-bev.png.
class PreviewMaker {
 public:
  // The recorded sensor places dense clouds' returns; throws trellis::Error when none is recorded.
  explicit PreviewMaker(const DatasetInfo& dataset);
  // Paths relative to the dataset folder, with their pictures.
  std::vector<std::pair<std::string, RgbImage>> pictures(const std::string& stem, const Cloud& cloud,
                                                         const Pose& worldFromCloud) const;

 private:
  ScanPixels pixels_;
};

}  // namespace trellis
