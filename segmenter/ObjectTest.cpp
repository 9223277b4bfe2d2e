#include "segmenter/ObjectTest.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace trellis::segmenter {

namespace {

// The scan as a range image: which point sits in each pixel, and the angular pixel spacing.
struct ScanImage {
  int width = 0, height = 0;
  std::vector<int> point;   // pixel -> point index, -1 = empty
  std::vector<int> owner;   // point -> the point holding its pixel (itself, or the nearer one)
  double rowStep = 0, colStep = 0;  // rad
};

float elevationOf(const Eigen::Vector3f& p) { return std::atan2(p.z(), std::hypot(p.x(), p.y())); }

ScanImage imageOf(const LabelledCloud& cloud, const ObjectConfig& config) {
  ScanImage image;
  const std::size_t n = cloud.points.size();
  image.owner.assign(n, -1);
  if (cloud.organized() && static_cast<std::size_t>(cloud.width) * cloud.height == n) {
    image.width = static_cast<int>(cloud.width);
    image.height = static_cast<int>(cloud.height);
    image.point.assign(n, -1);
    float lo = 10, hi = -10;
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud.hasReturn(i)) continue;
      image.point[i] = image.owner[i] = static_cast<int>(i);
      const float e = elevationOf(cloud.points[i]);
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
    // The sensor's own row spacing, from the elevations its returns span.
    image.rowStep = hi > lo ? static_cast<double>(hi - lo) / (image.height - 1)
                            : config.verticalFovDeg * M_PI / 180.0 / (image.height - 1);
  } else {
    // Spherical projection onto the sensor's grid (rows evenly over the vertical field of view);
    // where two points share a pixel the nearer holds it and the other follows its decision.
    image.width = config.columns;
    image.height = config.rows;
    image.point.assign(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), -1);
    const double fov = config.verticalFovDeg * M_PI / 180.0;
    image.rowStep = fov / (image.height - 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud.hasReturn(i)) continue;
      const Eigen::Vector3f& p = cloud.points[i];
      const double row = std::round((0.5 * fov - elevationOf(p)) / image.rowStep);
      const double col = std::floor((std::atan2(p.y(), p.x()) + M_PI) / (2 * M_PI) * image.width);
      const int r = std::clamp(static_cast<int>(row), 0, image.height - 1);
      const int c = std::clamp(static_cast<int>(col), 0, image.width - 1);
      int& held = image.point[static_cast<std::size_t>(r * image.width + c)];
      if (held < 0 || p.squaredNorm() < cloud.points[static_cast<std::size_t>(held)].squaredNorm())
        held = static_cast<int>(i);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud.hasReturn(i)) continue;
      const Eigen::Vector3f& p = cloud.points[i];
      const double row = std::round((0.5 * fov - elevationOf(p)) / image.rowStep);
      const double col = std::floor((std::atan2(p.y(), p.x()) + M_PI) / (2 * M_PI) * image.width);
      const int r = std::clamp(static_cast<int>(row), 0, image.height - 1);
      const int c = std::clamp(static_cast<int>(col), 0, image.width - 1);
      image.owner[i] = image.point[static_cast<std::size_t>(r * image.width + c)];
    }
  }
  image.colStep = 2 * M_PI / image.width;
  return image;
}

struct Direction {
  int dr, dc;
};
constexpr Direction kDirections[4] = {{0, 1}, {1, 0}, {1, 1}, {1, -1}};

// Line entries besides point indices.
constexpr int kEmpty = -1;   // no return
constexpr int kBorder = -2;  // beyond the image's top or bottom row
constexpr float kGrazingFootprints = 20.0f;

class ObjectTest {
 public:
  ObjectTest(const LabelledCloud& cloud, const std::vector<std::uint8_t>& candidate, const ObjectConfig& config)
      : cloud_(cloud), candidate_(candidate), config_(config), image_(imageOf(cloud, config)),
        range_(cloud.points.size(), 0.0f), slender_(cloud.points.size(), 0), parent_(cloud.points.size()) {
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      if (cloud.hasReturn(i)) range_[i] = cloud.points[i].norm();
      parent_[i] = static_cast<int>(i);
    }
  }

  std::vector<std::uint8_t> run() {
    for (const Direction& d : kDirections) walkLines(d);
    joinPiecesInSpace();
    return keepLatticeObjects();
  }

 private:
  bool isCandidate(int i) const {
    return i >= 0 && candidate_[static_cast<std::size_t>(i)] && image_.owner[static_cast<std::size_t>(i)] == i;
  }
  const Eigen::Vector3f& at(int i) const { return cloud_.points[static_cast<std::size_t>(i)]; }
  float range(int i) const { return range_[static_cast<std::size_t>(i)]; }
  // How far apart two neighbouring pixels along the current direction may be on one surface.
  float limit(int i) const {
    return std::max(static_cast<float>(config_.minLink),
                    static_cast<float>(config_.linkPixels) * footprint_ * range(i));
  }
  int pixel(int r, int c) const {
    c %= image_.width;
    if (c < 0) c += image_.width;
    return image_.point[static_cast<std::size_t>(r * image_.width + c)];
  }

  // b follows a (`pixels` steps on) on one surface: close in 3D, or in line with the point before
  // a or the one after b - a surface seen at a grazing angle (up to ~87 deg from the ray, steps of
  // up to 20 pixel footprints) has big but steady steps.
  bool linked(int before, int a, int b, int after, int pixels) const {
    const float l = limit(a);
    const float gap = (at(a) - at(b)).norm();
    if (gap <= l * static_cast<float>(pixels)) return true;
    if (gap > kGrazingFootprints * footprint_ * range(a) * static_cast<float>(pixels)) return false;
    if (before >= 0 && (at(b) - 2 * at(a) + at(before)).norm() <= l) return true;
    return after >= 0 && (at(after) - 2 * at(b) + at(a)).norm() <= l;
  }
  // A run's end at point `end` with `beyond` the next entry is the member's own edge when what
  // lies beyond is sky, background, or the ground it stands or lies on (everything that is not a
  // candidate is ground here); an image border or an occluder in front says nothing about the
  // run's width.
  bool bounded(int end, int beyond) const {
    if (beyond == kBorder) return false;
    if (beyond == kEmpty) return true;
    if (isCandidate(beyond)) return range(beyond) > range(end) + limit(end);
    return range(beyond) > range(end) - limit(end);
  }

  // Splits one line of entries into runs of linked candidates, joins each run into one object,
  // and marks the points of each run that is bounded at both ends and at most a member wide as slender.
  // A single empty pixel between two linked candidates (a dropout) is bridged. `cyclic` lines
  // (rows, 360 deg) start at a non-candidate entry and wrap back to it.
  void walk(const std::vector<int>& line, bool cyclic) {
    const int n = static_cast<int>(line.size());
    const auto entry = [&](int k) {
      if (k < 0) return cyclic ? line[static_cast<std::size_t>(n - 1)] : kBorder;
      if (k >= n) return cyclic ? line[0] : kBorder;
      return line[static_cast<std::size_t>(k)];
    };
    const auto candidateAt = [&](int k) {
      const int e = entry(k);
      return isCandidate(e) ? e : kEmpty;
    };
    run_.clear();
    int before = kBorder;  // the entry before the open run
    const auto close = [&](int beyond) {
      if (run_.empty()) return;
      const int first = run_.front(), last = run_.back();
      const float r = 0.5f * (range(first) + range(last));
      const float width = (at(first) - at(last)).norm() + footprint_ * r;
      const float widest = std::max(static_cast<float>(config_.maxMemberWidth), 2.0f * footprint_ * r);
      if (width <= widest && bounded(first, before) && bounded(last, beyond))
        for (int i : run_) slender_[static_cast<std::size_t>(i)] = 1;
      run_.clear();
    };
    for (int k = 0; k < n; ++k) {
      const int e = entry(k);
      if (isCandidate(e)) {
        if (!run_.empty()) {
          const int last = run_.back();
          const int pixels = entry(k - 1) == last ? 1 : 2;
          const int beforeLast = run_.size() > 1 ? run_[run_.size() - 2] : kEmpty;
          if (linked(beforeLast, last, e, candidateAt(k + 1), pixels)) {
            unite(last, e);
            run_.push_back(e);
            continue;
          }
          close(entry(k - 1) == last ? e : kEmpty);
        }
        before = entry(k - 1);
        run_.push_back(e);
        continue;
      }
      if (run_.empty()) continue;
      const bool dropout = e == kEmpty && entry(k - 1) == run_.back() && isCandidate(entry(k + 1));
      if (!dropout) close(e);
    }
    close(entry(n));
  }

  void walkLines(const Direction& d) {
    footprint_ = static_cast<float>(std::hypot(d.dr * image_.rowStep, d.dc * image_.colStep));
    const int w = image_.width, h = image_.height;
    std::vector<int> line;
    if (d.dr == 0) {  // rows wrap around 360 deg: each starts at a pixel that is no candidate
      for (int r = 0; r < h; ++r) {
        int start = 0;
        while (start < w && isCandidate(pixel(r, start))) ++start;
        line.clear();
        for (int k = 0; k < w; ++k) line.push_back(pixel(r, start + k));
        walk(line, start < w);
      }
      return;
    }
    for (int c = 0; c < w; ++c) {  // columns and diagonals, from the top row down
      line.clear();
      for (int r = 0; r < h; ++r) line.push_back(pixel(r, c + d.dc * r));
      walk(line, false);
    }
  }

  int root(int a) {
    while (parent_[static_cast<std::size_t>(a)] != a)
      a = parent_[static_cast<std::size_t>(a)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(a)])];
    return a;
  }
  void unite(int a, int b) {
    a = root(a);
    b = root(b);
    if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }

  // Pieces of one object split in the image by something in front of them (a post across a
  // beam) are joined when they come within join_distance in 3D: one voxel grid, 26 neighbours.
  void joinPiecesInSpace() {
    const float leaf = static_cast<float>(config_.joinDistance);
    const auto key = [](long x, long y, long z) {
      return (static_cast<std::uint64_t>(x & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(y & 0x1FFFFF) << 21) |
             static_cast<std::uint64_t>(z & 0x1FFFFF);
    };
    std::unordered_map<std::uint64_t, int> voxels;
    std::vector<std::array<long, 3>> cells;
    for (std::size_t i = 0; i < cloud_.points.size(); ++i) {
      if (!isCandidate(static_cast<int>(i))) continue;
      const Eigen::Vector3f& p = cloud_.points[i];
      const std::array<long, 3> cell = {std::lround(std::floor(p.x() / leaf)), std::lround(std::floor(p.y() / leaf)),
                                        std::lround(std::floor(p.z() / leaf))};
      const auto [it, fresh] = voxels.emplace(key(cell[0], cell[1], cell[2]), static_cast<int>(i));
      if (fresh) cells.push_back(cell);
      else unite(it->second, static_cast<int>(i));
    }
    for (const auto& cell : cells) {
      const int here = voxels.at(key(cell[0], cell[1], cell[2]));
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy)
          for (long dz = -1; dz <= 1; ++dz) {
            const auto it = voxels.find(key(cell[0] + dx, cell[1] + dy, cell[2] + dz));
            if (it != voxels.end()) unite(here, it->second);
          }
    }
  }

  // An object stays when enough of it is slender.
  std::vector<std::uint8_t> keepLatticeObjects() {
    const std::size_t n = cloud_.points.size();
    std::vector<int> size(n, 0), slender(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!isCandidate(static_cast<int>(i))) continue;
      const auto r = static_cast<std::size_t>(root(static_cast<int>(i)));
      ++size[r];
      slender[r] += slender_[i];
    }
    std::vector<std::uint8_t> keep(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!candidate_[i] || !isCandidate(image_.owner[i])) continue;  // its pixel holds something else
      const auto r = static_cast<std::size_t>(root(image_.owner[i]));
      keep[i] = slender[r] >= config_.minSlenderFraction * size[r];
    }
    return keep;
  }

  const LabelledCloud& cloud_;
  const std::vector<std::uint8_t>& candidate_;
  const ObjectConfig& config_;
  ScanImage image_;
  std::vector<float> range_;
  std::vector<std::uint8_t> slender_;
  std::vector<int> parent_;
  std::vector<int> run_;
  float footprint_ = 0;  // pixel footprint per metre of range along the current direction
};

}  // namespace

std::vector<std::uint8_t> latticeObjects(const LabelledCloud& cloud, const std::vector<std::uint8_t>& candidate,
                                         const ObjectConfig& config) {
  return ObjectTest(cloud, candidate, config).run();
}

}  // namespace trellis::segmenter
