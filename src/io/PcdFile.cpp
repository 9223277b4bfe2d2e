#include "trellis/io/PcdFile.hpp"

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
  const fs::path target(path);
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
  std::error_code ignored;
  if (status != 0) {
    fs::remove(temporary, ignored);
    throw Error(path + ": cannot write the cloud (folder missing, not writable, or disk full)");
  }
  std::error_code renameError;
  fs::rename(temporary, target, renameError);
  if (renameError) {
    fs::remove(temporary, ignored);
    throw Error(path + ": cannot move the written cloud into place: " + renameError.message());
  }
}

}  // namespace trellis
