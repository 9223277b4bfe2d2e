// Heavy members (0.3-0.4 m sections) under the default object test: a 0.4 m box post seen across
// its corner is 0.57 m wide, wider than max_member_width, but it shows that corner (two flat faces,
// each at most a section wide, turning at the corner) and is slender; a round trunk as wide shows
// an arc and is not; a 0.6 m box is too wide across its corner, a 1.5 m block's faces too wide.
// (segmenter/README.md, rule 5 and "Heavy members".)
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "trellis/segmenter/LatticeObjects.hpp"

using namespace trellis::segmenter;

namespace {
constexpr std::uint32_t kBox = 2, kBigBox = 3, kTrunk = 4;
constexpr float kDepth = 1.8f;  // the sensor above the ground

struct Trunk {
  Eigen::Vector2f centre;
  float radius, height;
};

// The ray from the origin along d against a vertical cylinder standing on the ground; +inf when
// missed.
float hitTrunk(const Eigen::Vector3f& d, const Trunk& t) {
  const Eigen::Vector2f dxy(d.x(), d.y());
  const float a = dxy.squaredNorm(), b = dxy.dot(t.centre), c = t.centre.squaredNorm() - t.radius * t.radius;
  const float disc = b * b - a * c;
  if (a < 1e-12f || disc < 0) return std::numeric_limits<float>::infinity();
  const float s = (b - std::sqrt(disc)) / a;
  const float z = s * d.z();
  return s > 0 && z >= -kDepth && z <= -kDepth + t.height ? s : std::numeric_limits<float>::infinity();
}

// scanScene's scan of the boxes, with the trunks (class kTrunk) drawn over it where nearer.
trellis::LabelledCloud scanWithTrunks(const std::vector<trellis::test::Box>& boxes, const std::vector<Trunk>& trunks) {
  trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, kDepth, 3);
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.008f);
  const std::uint32_t rows = cloud.height, cols = cloud.width;
  for (std::uint32_t r = 0; r < rows; ++r) {
    const float elevation = static_cast<float>((22.5 - 45.0 * r / (rows - 1)) * M_PI / 180.0);
    for (std::uint32_t c = 0; c < cols; ++c) {
      const float azimuth = static_cast<float>(2.0 * M_PI * (1.0 - static_cast<double>(c) / cols));
      const Eigen::Vector3f d(std::cos(azimuth) * std::cos(elevation), std::sin(azimuth) * std::cos(elevation),
                              std::sin(elevation));
      const std::size_t i = r * cols + c;
      const float seen = cloud.classes[i] != 0 ? cloud.points[i].norm() : std::numeric_limits<float>::infinity();
      for (const Trunk& t : trunks) {
        const float s = hitTrunk(d, t);
        if (s < seen) {
          cloud.points[i] = d * (s + noise(rng));
          cloud.classes[i] = kTrunk;
        }
      }
    }
  }
  return cloud;
}

std::vector<std::uint8_t> ofClass(const trellis::LabelledCloud& cloud, std::uint32_t label) {
  std::vector<std::uint8_t> mask(cloud.points.size(), 0);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) mask[i] = cloud.classes[i] == label;
  return mask;
}
}  // namespace

TEST(HeavyMembers, BoxSeenAcrossItsCornerIsSlenderRoundTrunkIsNot) {
  const float ground = -kDepth;
  std::vector<trellis::test::Box> boxes;
  // 0.4 m posts on the diagonals, 3.5 m away: the rows cross them corner first (0.57 m).
  for (const auto& xy : std::vector<Eigen::Vector2f>{{2.5f, 2.5f}, {-2.5f, -2.5f}})
    boxes.push_back({{xy.x() - 0.2f, xy.y() - 0.2f, ground}, {xy.x() + 0.2f, xy.y() + 0.2f, ground + 4.0f}, kBox});
  // A 0.6 m post the same way: 0.85 m across its corner, wider than any member; and a 1.5 m block
  // seen across its vertical edge: two flat faces at a corner, each wider than a member.
  boxes.push_back({{-2.8f, 2.2f, ground}, {-2.2f, 2.8f, ground + 4.0f}, kBigBox});
  boxes.push_back({{2.2f, -4.2f, ground}, {3.7f, -2.7f, ground + 1.5f}, kBigBox});
  // 0.55 m round trunks as far: about as wide as the 0.4 m box across its corner.
  const std::vector<Trunk> trunks = {{{3.5f, 0.0f}, 0.275f, 4.0f}, {{0.0f, -3.5f}, 0.275f, 4.0f}};
  const trellis::LabelledCloud cloud = scanWithTrunks(boxes, trunks);
  const ObjectConfig config;  // the default: max_member_width 0.4 m
  const ScanGrid grid = scanGridOf(cloud, config);
  const std::vector<std::uint8_t> box = ofClass(cloud, kBox), big = ofClass(cloud, kBigBox), trunk = ofClass(cloud, kTrunk);
  ASSERT_GT(std::count(box.begin(), box.end(), 1), 500);
  ASSERT_GT(std::count(trunk.begin(), trunk.end(), 1), 500);
  // Rows cross the posts; columns run along them (wide): about half of each post's points are seen
  // slender in rows and columns.
  EXPECT_GT(slenderShare(cloud, grid, box, config), 0.8);
  EXPECT_LT(slenderShare(cloud, grid, trunk, config), 0.1);
  EXPECT_LT(slenderShare(cloud, grid, big, config), 0.1);
}

// A 0.4 m box post seen square-on shows one flat face, 0.4 m wide. The run across it spans the
// pixels that hit it: its chord is up to a pixel footprint short of the face, and the width
// estimate (chord + one footprint) is off by up to a footprint either way, by the phase of the
// columns on the face. A vertical post has one phase for all its rows, so the whole post was
// slender or wide by that phase alone: at 2.5, 3.2, 4.0 and 5.0 m (these posts) every row's
// estimate is 0.41-0.42 m and each post was wide (segmenter/README.md, rule 5: a member is
// member-wide when its chord is at most max_member_width). 0.55 m posts stay wide.
TEST(HeavyMembers, AFaceAsWideAsTheWidestMemberIsSlenderAtAnyPhase) {
  const float ground = -kDepth;
  constexpr std::uint32_t kWide = 5;
  std::vector<trellis::test::Box> boxes;
  // Faces towards the sensor: each post on an axis, its front face square to the ray.
  const auto post = [&](Eigen::Vector2f centre, float side, std::uint32_t label) {
    boxes.push_back({{centre.x() - side / 2, centre.y() - side / 2, ground},
                     {centre.x() + side / 2, centre.y() + side / 2, ground + 4.0f}, label});
  };
  post({2.5f, 0.0f}, 0.4f, kBox);
  post({-3.2f, 0.0f}, 0.4f, kBox);
  post({0.0f, 4.0f}, 0.4f, kBox);
  post({0.0f, -5.0f}, 0.4f, kBox);
  post({3.5f, 1.8f}, 0.55f, kWide);  // 0.55 m sections, a face and a side in view: wider than any member
  post({-1.8f, -3.5f}, 0.55f, kWide);
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, kDepth, 6);
  const ObjectConfig config;
  const ScanGrid grid = scanGridOf(cloud, config);
  const std::vector<std::uint8_t> box = ofClass(cloud, kBox), wide = ofClass(cloud, kWide);
  ASSERT_GT(std::count(box.begin(), box.end(), 1), 1000);
  ASSERT_GT(std::count(wide.begin(), wide.end(), 1), 500);
  // Rows cross the posts (slender), columns run along them (wide): about half in rows and
  // columns, as the corner test above.
  EXPECT_GT(slenderShare(cloud, grid, box, config), 0.8);
  EXPECT_LT(slenderShare(cloud, grid, wide, config), 0.1);
}

// The plane check (GroundChoice.hpp) asks slenderShare whether a band is a lattice face. A beam
// 0.15 m above the sensor fills the top of the view: rows run along it (wide), columns cross it
// but end at the image border, so no run through it is bounded; it is neither slender nor wide
// both ways, and like the object test's vote the share must not count it. Counted, its ~5000
// pixels outweighed the posts seen around it, and a face of members next to the sensor was taken
// for the ground (final floodlight_mast: the sensor 0.25 m off its headframe).
TEST(HeavyMembers, AMemberCutByTheViewIsNoEvidenceInTheSlenderShare) {
  const float ground = -kDepth;
  std::vector<trellis::test::Box> boxes;
  boxes.push_back({{0.3f, -0.8f, 0.15f}, {0.6f, 0.8f, 0.45f}, kBigBox});  // the beam over the sensor
  for (const auto& xy : std::vector<Eigen::Vector2f>{{-3.0f, 0.5f}, {-3.0f, -0.5f}, {0.5f, -3.0f}, {0.5f, 3.0f}})
    boxes.push_back({{xy.x() - 0.05f, xy.y() - 0.05f, ground}, {xy.x() + 0.05f, xy.y() + 0.05f, 2.0f}, kBox});
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, kDepth, 4);
  const ObjectConfig config;
  const ScanGrid grid = scanGridOf(cloud, config);
  const std::vector<std::uint8_t> beam = ofClass(cloud, kBigBox), posts = ofClass(cloud, kBox);
  std::vector<std::uint8_t> face(cloud.points.size(), 0);
  for (std::size_t i = 0; i < face.size(); ++i) face[i] = beam[i] || posts[i];
  const auto beamPoints = std::count(beam.begin(), beam.end(), 1);
  const auto postPoints = std::count(posts.begin(), posts.end(), 1);
  ASSERT_GT(beamPoints, 2 * postPoints);  // the beam alone outweighs the posts
  ASSERT_GT(postPoints, 300);
  EXPECT_GT(slenderShare(cloud, grid, posts, config), 0.8);
  // The face passes as a lattice (the plane check's bound); counting the beam it did not.
  EXPECT_GT(slenderShare(cloud, grid, face, config), config.minSlenderFraction);
}
