#include "trellis/dataset/KittiFiles.hpp"

#include <cmath>
#include <vector>

#include "trellis/io/AtomicFile.hpp"

namespace trellis {

void writeKittiFiles(const std::string& binPath, const std::string& labelPath, const Cloud& cloud) {
  std::vector<float> scan;
  std::vector<std::uint32_t> labels;
  scan.reserve(4 * cloud.size());
  labels.reserve(cloud.size());
  for (const auto& p : cloud.points) {
    if (!std::isfinite(p.x)) continue;
    scan.insert(scan.end(), {p.x, p.y, p.z, static_cast<float>(p.reflectivity) / 255.0f});
    labels.push_back((p.label & 0xFFFFu) | (p.instance << 16));
  }
  writeFileAtomically(binPath, scan.data(), scan.size() * sizeof(float));
  writeFileAtomically(labelPath, labels.data(), labels.size() * sizeof(std::uint32_t));
}

}  // namespace trellis
