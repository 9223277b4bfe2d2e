// Segmenter configs: every shipped one loads, unknown keys name file and line, the resolved YAML
// reads back to the same values.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "segmenter/SegmenterConfig.hpp"

using namespace trellis::segmenter;

namespace {
std::string configPath(const std::string& name) {
  return std::string(TRELLIS_SOURCE_DIR) + "/segmenter/configs/" + name + ".yaml";
}
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
std::string errorOf(const std::string& path) {
  try {
    loadSegmenterConfig(path);
  } catch (const trellis::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SegmenterConfig, EveryShippedConfigLoads) {
  for (const char* name : {"ratio", "module", "hybrid", "without_coarse", "without_fine", "improved"}) {
    SegmenterConfig c;
    ASSERT_NO_THROW(c = loadSegmenterConfig(configPath(name))) << name;
    EXPECT_EQ(c.name, name);
  }
  const SegmenterConfig ratio = loadSegmenterConfig(configPath("ratio"));
  EXPECT_EQ(ratio.fine.test, ClusterTest::kRatio);
  const SegmenterConfig withoutCoarse = loadSegmenterConfig(configPath("without_coarse"));
  EXPECT_FALSE(withoutCoarse.coarse.enabled);
  EXPECT_DOUBLE_EQ(withoutCoarse.fine.maxRatio, 0.1);
  EXPECT_DOUBLE_EQ(withoutCoarse.fine.maxModule, 2.0);
  EXPECT_FALSE(loadSegmenterConfig(configPath("without_fine")).fine.enabled);
}

TEST(SegmenterConfig, UnknownKeyNamesFileAndLine) {
  const std::string path = writeTemp("bad_key.yaml", "name: x\ncoarse:\n  distance: 0.5\n  distanse: 0.3\n");
  const std::string message = errorOf(path);
  EXPECT_NE(message.find(path + ":4"), std::string::npos) << message;
  EXPECT_NE(message.find("distanse"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'distance'"), std::string::npos) << message;

  const std::string top = writeTemp("bad_top.yaml", "name: x\nimplementation: fast\ndensty: {}\n");
  EXPECT_NE(errorOf(top).find(top + ":3"), std::string::npos) << errorOf(top);
  const std::string impl = writeTemp("bad_impl.yaml", "implementation: quick\n");
  EXPECT_NE(errorOf(impl).find(impl + ":1"), std::string::npos) << errorOf(impl);
  EXPECT_NE(errorOf("/nonexistent/seg.yaml").find("/nonexistent/seg.yaml"), std::string::npos);

  // The improved sections are as strict: a misspelt key, a share above 1, zero planes to try.
  const std::string objects = writeTemp("bad_objects.yaml", "objects:\n  enabled: true\n  max_member_widht: 0.4\n");
  EXPECT_NE(errorOf(objects).find(objects + ":3"), std::string::npos) << errorOf(objects);
  EXPECT_NE(errorOf(objects).find("did you mean 'max_member_width'"), std::string::npos) << errorOf(objects);
  const std::string share = writeTemp("bad_share.yaml", "objects:\n  min_slender_fraction: 2\n");
  EXPECT_NE(errorOf(share).find(share + ":2"), std::string::npos) << errorOf(share);
  const std::string planes = writeTemp("bad_planes.yaml", "coarse:\n  plane_attempts: 0\n");
  EXPECT_NE(errorOf(planes).find(planes + ":2"), std::string::npos) << errorOf(planes);
}

TEST(SegmenterConfig, ResolvedYamlRoundTrips) {
  SegmenterConfig c = loadSegmenterConfig(configPath("improved"));
  const std::string path = writeTemp("resolved.yaml", toYaml(c));
  const SegmenterConfig back = loadSegmenterConfig(path);
  EXPECT_EQ(toYaml(back), toYaml(c));
}
