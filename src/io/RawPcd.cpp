#include "trellis/io/RawPcd.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include "trellis/core/Error.hpp"

namespace trellis {

namespace {
template <typename T>
double valueAt(const std::uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof(T));
  return static_cast<double>(value);
}

// What a PCD header claims, read without PCL: PCL's readHeader already allocates the points the
// header claims, so those must first be bounded by what the file holds.
struct ClaimedLayout {
  std::uintmax_t points = 0;     // the larger of POINTS and WIDTH x HEIGHT
  std::uintmax_t pointStep = 0;  // bytes per point: sum of SIZE x COUNT
  std::uintmax_t values = 0;     // numbers per point: sum of COUNT
  std::string data;              // ascii, binary, binary_compressed
  std::uintmax_t dataOffset = 0;
  // What makes the header inconsistent, "" when nothing: PCL's ascii reader writes past its buffer
  // when FIELDS, SIZE, TYPE and COUNT disagree, so they must agree before PCL reads.
  std::string problem;
};

// A header number as PCL reads it, or more: PCL's stream extraction takes the digits a token
// starts with and stops at the first other byte (a NUL too), so "88888888888\0..." is 88888888888
// points to it. Saturated; a sign counts as the largest number (no header number is negative, and
// an unsigned extraction of "-1" wraps to the largest), so a bound never under-counts.
std::uintmax_t headerNumber(const std::string& token) {
  constexpr std::uintmax_t kLargest = std::numeric_limits<std::uintmax_t>::max();
  std::size_t at = 0;
  if (at < token.size() && token[at] == '+') ++at;
  if (at < token.size() && token[at] == '-') return kLargest;
  std::uintmax_t value = 0;
  for (; at < token.size() && token[at] >= '0' && token[at] <= '9'; ++at) {
    const auto digit = static_cast<std::uintmax_t>(token[at] - '0');
    if (value > (kLargest - digit) / 10) return kLargest;
    value = value * 10 + digit;
  }
  return value;
}

ClaimedLayout readClaimedLayout(std::istream& in) {
  ClaimedLayout layout;
  std::vector<std::uintmax_t> sizes, counts;
  std::vector<std::string> names, types, seen;
  std::uintmax_t width = 0, height = 0;
  std::string line;
  const auto inconsistent = [&](const std::string& what) {
    if (layout.problem.empty()) layout.problem = what;
  };
  // A header is a few hundred bytes; one without DATA in its first 1 MB is no PCD header.
  for (std::size_t lines = 0; lines < 10000 && in.tellg() < (1 << 20) && std::getline(in, line); ++lines) {
    std::istringstream words(line);
    std::string key, token;
    words >> key;
    std::vector<std::string> tokens;
    while (words >> token) tokens.push_back(token);
    const std::uintmax_t first = tokens.empty() ? 0 : headerNumber(tokens[0]);
    if (key.empty() || key[0] == '#') continue;
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) inconsistent("the header has two " + key + " lines");
    seen.push_back(key);
    if (key == "FIELDS" || key == "COLUMNS") {
      names = tokens;
    } else if (key == "TYPE") {
      types = tokens;
    } else if (key == "SIZE" || key == "COUNT") {
      auto& list = key == "SIZE" ? sizes : counts;
      for (const auto& t : tokens) list.push_back(std::min<std::uintmax_t>(headerNumber(t), 1u << 20));
    } else if (key == "WIDTH") {
      width = first;
    } else if (key == "HEIGHT") {
      height = first;
    } else if (key == "POINTS") {
      layout.points = first;
    } else if (key == "DATA") {
      layout.data = tokens.empty() ? "" : tokens[0];
      layout.dataOffset = static_cast<std::uintmax_t>(std::max<std::streamoff>(in.tellg(), 0));
      break;
    }
  }
  if (names.empty()) inconsistent("the header has no FIELDS");
  if (sizes.size() != names.size() || types.size() != names.size() || (!counts.empty() && counts.size() != names.size()))
    inconsistent("FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  for (std::uintmax_t size : sizes)
    if (size != 1 && size != 2 && size != 4 && size != 8) inconsistent("a SIZE is not 1, 2, 4 or 8");
  for (const std::string& type : types)
    if (type != "I" && type != "U" && type != "F") inconsistent("a TYPE is not I, U or F");
  for (std::uintmax_t count : counts)
    if (count < 1) inconsistent("a COUNT is below 1");
  if (layout.data != "ascii" && layout.data != "binary" && layout.data != "binary_compressed")
    inconsistent("DATA is not ascii, binary or binary_compressed");
  const std::uintmax_t cap = std::uintmax_t{1} << 32;
  layout.points = std::max(layout.points, std::min(width, cap) * std::min(height, cap));
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::uintmax_t count = i < counts.size() ? std::max<std::uintmax_t>(counts[i], 1) : 1;
    layout.pointStep += sizes[i] * count;
    layout.values += count;
  }
  return layout;
}

void checkClaimedSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const ClaimedLayout claimed = readClaimedLayout(in);
  std::error_code ec;
  const std::uintmax_t fileSize = std::filesystem::file_size(path, ec);
  if (ec || claimed.dataOffset == 0 || claimed.dataOffset > fileSize)
    throw Error(path + ": not a readable PCD file (no DATA line in the header)");
  if (!claimed.problem.empty()) throw Error(path + ": not a readable PCD file: " + claimed.problem);
  const std::uintmax_t held = fileSize - claimed.dataOffset;
  const std::uintmax_t step = std::max<std::uintmax_t>(claimed.pointStep, 1);
  const auto tooMany = [&](const std::string& what) {
    return Error(path + ": not a readable PCD file: the header claims " + std::to_string(claimed.points) + " points, more than its " +
                 std::to_string(held) + " data bytes " + what);
  };
  if (claimed.data == "ascii") {
    // Every value takes at least one character and a separator.
    if (claimed.points > held / (2 * std::max<std::uintmax_t>(claimed.values, 1)) + 1)
      throw tooMany("can hold as text");
  } else if (claimed.data == "binary_compressed") {
    // Compressed and uncompressed sizes (uint32 each), then LZF data, which expands at most ~88
    // times (a 3-byte back reference copies up to 264 bytes).
    std::uint32_t sizes[2] = {0, 0};
    in.clear();
    in.seekg(static_cast<std::streamoff>(claimed.dataOffset));
    if (held < sizeof sizes || !in.read(reinterpret_cast<char*>(sizes), sizeof sizes) ||
        sizes[0] > held - sizeof sizes)
      throw Error(path + ": not a readable PCD file: its binary_compressed data is truncated");
    const std::uintmax_t expandable = 100 * static_cast<std::uintmax_t>(sizes[0]) + 1024;
    // PCL only warns when the uncompressed size is not the header's points x point step, then
    // reads the header's layout out of the smaller buffer.
    if (claimed.points > expandable / step || sizes[1] > expandable)
      throw Error(path + ": not a readable PCD file: binary_compressed, it claims " + std::to_string(claimed.points) + " points (" +
                  std::to_string(sizes[1]) + " bytes) from " + std::to_string(sizes[0]) +
                  " compressed bytes, more than LZF can expand them to");
    if (sizes[1] != claimed.points * claimed.pointStep)
      throw Error(path + ": not a readable PCD file: binary_compressed, its " + std::to_string(sizes[1]) +
                  " uncompressed bytes are not the header's " + std::to_string(claimed.points) + " points x " +
                  std::to_string(claimed.pointStep) + " bytes");
  } else if (claimed.points > held / step) {
    throw tooMany("hold (truncated file?)");
  }
}

// Fields the readers look up by name must exist once and have a readable type.
void checkFields(const std::string& path, const pcl::PCLPointCloud2& cloud) {
  for (std::size_t i = 0; i < cloud.fields.size(); ++i) {
    const pcl::PCLPointField& f = cloud.fields[i];
    if (pcl::getFieldSize(f.datatype) == 0)
      throw Error(path + ": PCD field '" + f.name + "' has an unsupported SIZE/TYPE (SIZE must be 1, 2, 4 or 8)");
    for (std::size_t j = 0; j < i; ++j)
      if (cloud.fields[j].name == f.name && f.name != "_")
        throw Error(path + ": PCD field '" + f.name + "' appears twice in FIELDS");
    if (f.offset + static_cast<std::size_t>(pcl::getFieldSize(f.datatype)) * std::max<std::uint32_t>(f.count, 1) >
        cloud.point_step)
      throw Error(path + ": PCD field '" + f.name + "' lies outside the point");
  }
}

// PCL's reader throws std::out_of_range (and more) on some malformed headers.
template <typename Read>
int pclRead(const std::string& path, const Read& read) {
  try {
    return read();
  } catch (const std::exception& e) {
    throw Error(path + ": not a readable PCD file (" + e.what() + ")");
  }
}

}  // namespace

pcl::PCLPointCloud2 readRawPcd(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not a PCD file");
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": no such file");
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  checkClaimedSize(path);
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  int dataType = 0;
  unsigned int dataOffset = 0;
  if (pclRead(path, [&] { return reader.readHeader(path, header, origin, orientation, version, dataType, dataOffset); }) < 0 ||
      header.fields.empty() || header.point_step == 0 ||
      (dataType == 1 && static_cast<std::uintmax_t>(dataOffset) +
                                static_cast<std::uintmax_t>(header.width) * header.height * header.point_step >
                            std::filesystem::file_size(path, ec)))
    throw Error(path + ": not a readable PCD file (bad or truncated header)");
  checkFields(path, header);
  pcl::PCLPointCloud2 raw;
  if (pclRead(path, [&] { return reader.read(path, raw, origin, orientation, version); }) < 0)
    throw Error(path + ": not a readable PCD file");
  if (raw.data.size() < static_cast<std::size_t>(raw.width) * raw.height * raw.point_step)
    throw Error(path + ": PCD data is truncated");
  checkFields(path, raw);
  return raw;
}

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const char* name) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

double fieldValue(const std::uint8_t* at, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: return valueAt<std::int8_t>(at);
    case pcl::PCLPointField::UINT8: return valueAt<std::uint8_t>(at);
    case pcl::PCLPointField::INT16: return valueAt<std::int16_t>(at);
    case pcl::PCLPointField::UINT16: return valueAt<std::uint16_t>(at);
    case pcl::PCLPointField::INT32: return valueAt<std::int32_t>(at);
    case pcl::PCLPointField::UINT32: return valueAt<std::uint32_t>(at);
    case pcl::PCLPointField::FLOAT32: return valueAt<float>(at);
    case pcl::PCLPointField::FLOAT64: return valueAt<double>(at);
    default: return std::nan("");
  }
}

}  // namespace trellis
