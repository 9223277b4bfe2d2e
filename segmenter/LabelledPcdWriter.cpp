#include "segmenter/LabelledPcdWriter.hpp"

#include <cstring>
#include <sstream>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

namespace trellis::segmenter {

void writeLabelledPcd(const std::string& path, const LabelledCloud& cloud,
                      const std::vector<std::uint8_t>& labels) {
  const std::size_t n = cloud.points.size();
  if (labels.size() != n) throw Error(path + ": label count does not match the cloud");
  const std::uint32_t width = cloud.width > 0 ? cloud.width : static_cast<std::uint32_t>(n);
  const std::uint32_t height = cloud.height > 0 ? cloud.height : 1;
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format\n"
         << "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
         << "WIDTH " << width << "\nHEIGHT " << height << "\nVIEWPOINT 0 0 0 1 0 0 0\n"
         << "POINTS " << n << "\nDATA binary\n";
  std::string bytes = header.str();
  const std::size_t offset = bytes.size();
  bytes.resize(offset + n * 16);
  char* out = bytes.data() + offset;
  for (std::size_t i = 0; i < n; ++i, out += 16) {
    const std::uint32_t label = cloud.hasReturn(i) ? labels[i] : 0u;
    std::memcpy(out, cloud.points[i].data(), 12);
    std::memcpy(out + 12, &label, 4);
  }
  trellis::writeFileAtomically(path, bytes.data(), bytes.size());
}

}  // namespace trellis::segmenter
