#include "trellis/io/PcdFile.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <pcl/io/pcd_io.h>

#include "trellis/core/Error.hpp"
#include "trellis/core/NamedChoice.hpp"
#include "trellis/io/AtomicFile.hpp"

namespace trellis {

PcdEncoding pcdEncodingNamed(const std::string& name, const std::string& option) {
  return namedChoice<PcdEncoding, 3>(option, name,
                                     {{{"binary", PcdEncoding::kBinary},
                                       {"binary_compressed", PcdEncoding::kBinaryCompressed},
                                       {"ascii", PcdEncoding::kAscii}}});
}

void writeCloud(const std::string& path, const Cloud& cloud, PcdEncoding encoding) {
  namespace fs = std::filesystem;
  const fs::path temporary = temporaryPathFor(path);
  pcl::PCDWriter writer;
  int status = -1;
  try {
    switch (encoding) {
      case PcdEncoding::kBinary: status = writer.writeBinary(temporary.string(), cloud); break;
      case PcdEncoding::kBinaryCompressed:
        status = writer.writeBinaryCompressed(temporary.string(), cloud);
        break;
      case PcdEncoding::kAscii: status = writer.writeASCII(temporary.string(), cloud, 9); break;
    }
  } catch (const std::exception&) {
    status = -1;
  }
  // PCL's ascii writer does not check its stream: a full disk leaves a short file and success.
  // Its file holds one line per point after the 11 header lines, so a short one is found here.
  if (status == 0 && encoding == PcdEncoding::kAscii) {
    const std::string text = readWholeFile(temporary.string());
    if (static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) != 11 + cloud.size()) status = -1;
  }
  if (status != 0) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    std::size_t pointBytes = 0;
    for (const pcl::PCLPointField& field : pcl::getFields<OusterPoint>())
      pointBytes += pcl::getFieldSize(field.datatype) * field.count;
    // PCL keeps no errno: the reason is found from the file-size limit and the free space.
    throw Error(writeFailure(path, cloud.size() * pointBytes * (encoding == PcdEncoding::kAscii ? 3 : 1), 0));
  }
  moveIntoPlace(temporary.string(), path);
}

}  // namespace trellis
