// io/CloudReader on hostile PCD files (issue 12): the header's claims are bounded by the bytes the
// file holds before anything is allocated, odd fields and labels are one error naming the file,
// and coordinates no lidar measures are no return.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "trellis/core/Error.hpp"
#include "trellis/io/CloudReader.hpp"
#include "TempFolder.hpp"

using namespace trellis;

namespace {

std::string writeTemp(const std::string& name, const std::string& bytes) {
  static const std::filesystem::path dir = test::uniqueTempFolder("cloud-reader");
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

std::string header(const std::string& fields, const std::string& sizes, const std::string& types,
                   const std::string& counts, std::uint64_t width, const std::string& data) {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " +
         counts + "\nWIDTH " + std::to_string(width) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(width) + "\nDATA " + data + "\n";
}

std::string trellisAscii(const std::string& rows, std::uint64_t points) {
  return header("x y z label instance", "4 4 4 4 4", "F F F U U", "1 1 1 1 1", points, "ascii") + rows;
}

void expectError(const std::string& path, const std::string& fragment) {
  try {
    readLabelledCloud(path);
    FAIL() << "expected an error for " << path;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(CloudReader, ReadsAWellFormedCloud) {
  const LabelledCloud cloud = readLabelledCloud(writeTemp("good.pcd", trellisAscii("1 2 3 4 5\n-1 0 2 1 0\n", 2)));
  ASSERT_EQ(cloud.points.size(), 2u);
  EXPECT_EQ(cloud.labels, LabelConvention::kTrellis);
  EXPECT_EQ(cloud.classes[0], 4u);
  EXPECT_EQ(cloud.instances[0], 5u);
  EXPECT_FLOAT_EQ(cloud.points[1].x(), -1.0f);
}

// 2e9 points claimed in a few bytes: PCL's header reader alone would allocate 40 GB.
TEST(CloudReader, AsciiClaimingMorePointsThanTheFileHoldsIsRefused) {
  expectError(writeTemp("claims.pcd", trellisAscii("1 2 3 4 5\n", 2000000000)),
              "the header claims 2000000000 points, more than its 10 data bytes can hold as text");
}

TEST(CloudReader, BinaryClaimingMorePointsThanTheFileHoldsIsRefused) {
  const std::string data(20 * 3, '\0');
  expectError(writeTemp("claims-binary.pcd",
                        header("x y z label instance", "4 4 4 4 4", "F F F U U", "1 1 1 1 1", 100000000, "binary") + data),
              "the header claims 100000000 points");
}

// A 5 KB binary_compressed file whose sizes claim gigabytes (LZF cannot expand 5 KB that far).
TEST(CloudReader, CompressedSizesBeyondWhatLzfExpandsToAreRefused) {
  std::string body(8, '\0');
  const std::uint32_t sizes[2] = {5000, 4000000000u};
  body.replace(0, 8, reinterpret_cast<const char*>(sizes), 8);
  body += std::string(5000, 'x');
  expectError(writeTemp("compressed.pcd",
                        header("x y z label instance", "4 4 4 4 4", "F F F U U", "1 1 1 1 1", 200000000,
                               "binary_compressed") + body),
              "more than LZF can expand them to");
}

TEST(CloudReader, InconsistentHeadersAreRefused) {
  expectError(writeTemp("size0.pcd", header("x y z label", "4 4 0 4", "F F F U", "1 1 1 1", 1, "ascii") + "1 2 3 4\n"),
              "not a readable PCD file: a SIZE is not 1, 2, 4 or 8");
  // FIELDS and SIZE disagreeing made PCL's ascii reader write past its buffer (found by fuzzing).
  expectError(writeTemp("disagree.pcd", header("x y z label", "4 4 4", "F F F U", "1 1 1 1", 1, "ascii") + "1 2 3 4\n"),
              "FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  expectError(writeTemp("twice.pcd", header("x y z x", "4 4 4 4", "F F F F", "1 1 1 1", 1, "ascii") + "1 2 3 4\n"),
              "PCD field 'x' appears twice in FIELDS");
}

TEST(CloudReader, NaNOrFractionalLabelsAreRefusedNotReadAsClass0) {
  // A NaN label reads from a float field.
  const std::string floatLabel = header("x y z label instance", "4 4 4 4 4", "F F F F F", "1 1 1 1 1", 2, "ascii");
  expectError(writeTemp("nan-label.pcd", floatLabel + "1 2 3 1 0\n1 2 3 nan 0\n"),
              "point 1 has label nan; labels must be whole numbers 0..4294967295");
  expectError(writeTemp("fraction.pcd", floatLabel + "1 2 3 1.5 0\n1 2 3 1 0\n"), "point 0 has label 1.5");
  // The authors' layouts: label > 0 = structure, but NaN is no label at all.
  expectError(writeTemp("authors-nan.pcd", header("x y z label", "4 4 4 4", "F F F F", "1 1 1 1", 1, "ascii") +
                                               "1 2 3 nan\n"),
              "point 0 has label NaN, which is no label");
}

// A point no lidar measures (x = 1e30 overflowed the segmenter's cell keys) is no return.
TEST(CloudReader, CoordinatesBeyondAThousandKilometresAreNoReturn) {
  const LabelledCloud cloud = readLabelledCloud(writeTemp(
      "far.pcd", header("x y z label instance", "8 8 8 4 4", "F F F U U", "1 1 1 1 1", 2, "ascii") +
                     "1e30 0 0 1 1\n999999 -3 inf 2 2\n"));
  ASSERT_EQ(cloud.points.size(), 2u);
  EXPECT_FALSE(cloud.hasReturn(0));
  EXPECT_FALSE(cloud.hasReturn(1));
  EXPECT_FLOAT_EQ(cloud.points[1].x(), 999999.0f);
  EXPECT_EQ(cloud.classes[0], 1u);
}

TEST(CloudReader, FolderPassedAsACloudIsNamedSo) {
  const std::filesystem::path folder = std::filesystem::path(writeTemp("folder.pcd", "")).replace_extension(".d");
  std::filesystem::create_directory(folder);
  expectError(folder.string(), "is a folder, not a cloud file");
}

}  // namespace
