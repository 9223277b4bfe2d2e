#include "segmenter/LatticeObjects.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/Rng.hpp"

namespace trellis::segmenter {

namespace {

// The scan as a range image: which point sits in each pixel, and the angular pixel spacing.
struct ScanImage {
  int width = 0, height = 0;
  std::vector<int> point;   // pixel -> point index, -1 = empty
  std::vector<int> owner;   // point -> the point holding its pixel (itself, or the nearer one)
  double rowStep = 0, colStep = 0;  // rad
  // An empty pixel of an organized scan is a ray without a return: sky, or beyond the range. In
  // a projected dense cloud it may just as well be a point someone dropped (the authors cut the
  // ground to 25k points), so it says nothing.
  bool emptyIsSky = true;
};

ScanImage imageOf(const LabelledCloud& cloud, const ScanGrid& grid) {
  ScanImage image;
  const std::size_t n = cloud.points.size();
  image.owner.assign(n, -1);
  image.width = grid.columns;
  image.height = grid.rows;
  image.rowStep = grid.rowStep;
  image.colStep = grid.colStep;
  if (grid.organized) {
    image.point.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
      if (cloud.hasReturn(i)) image.point[i] = image.owner[i] = static_cast<int>(i);
    return image;
  }
  // A projected dense cloud: the nearer of two points in a pixel holds it, the other follows
  // its decision.
  image.emptyIsSky = false;
  image.point = grid.pointAt;
  for (std::size_t i = 0; i < n; ++i)
    if (grid.pixelOf[i] >= 0) image.owner[i] = grid.pointAt[static_cast<std::size_t>(grid.pixelOf[i])];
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

class LatticeVote {
 public:
  LatticeVote(const LabelledCloud& cloud, const ScanGrid& grid, const std::vector<std::uint8_t>& candidate,
              const ObjectConfig& config)
      : cloud_(cloud), candidate_(candidate), config_(config), image_(imageOf(cloud, grid)),
        range_(cloud.points.size(), 0.0f), candidateHere_(cloud.points.size(), 0), slender_(cloud.points.size(), 0),
        wideDirections_(cloud.points.size(), 0), parent_(cloud.points.size()) {
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      if (cloud.hasReturn(i)) range_[i] = cloud.points[i].norm();
      candidateHere_[i] = candidate[i] && image_.owner[i] == static_cast<int>(i);
      parent_[i] = static_cast<int>(i);
    }
  }

  std::vector<std::uint8_t> run() {
    for (const Direction& d : kDirections) walkLines(d, true);
    joinPiecesInSpace();
    return keepLatticeObjects();
  }

  // Rows and columns only: enough to tell ground (wide both ways) from members (narrow one way),
  // at half the cost.
  double slenderShare() {
    walkLines(kDirections[0], false);
    walkLines(kDirections[1], false);
    std::size_t seen = 0, slender = 0;
    for (std::size_t i = 0; i < cloud_.points.size(); ++i) {
      if (!candidateHere_[i]) continue;
      ++seen;
      slender += slender_[i] != 0;
    }
    return seen > 0 ? static_cast<double>(slender) / static_cast<double>(seen) : 0.0;
  }

 private:
  // A candidate that holds its own pixel (in a projected dense cloud the nearer of two does).
  bool isCandidate(int i) const { return i >= 0 && candidateHere_[static_cast<std::size_t>(i)]; }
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
    const float l = limit(a), l2 = l * l, steps = static_cast<float>(pixels * pixels);
    const float gap2 = (at(a) - at(b)).squaredNorm();
    if (gap2 <= l2 * steps) return true;
    const float grazing = kGrazingFootprints * footprint_ * range(a);
    if (gap2 > grazing * grazing * steps) return false;
    if (before >= 0 && (at(b) - 2 * at(a) + at(before)).squaredNorm() <= l2) return true;
    return after >= 0 && (at(after) - 2 * at(b) + at(a)).squaredNorm() <= l2;
  }
  // A run's end at point `end` with `beyond` the next entry is the member's own edge when what
  // lies beyond is sky, background, or the ground it stands or lies on (everything that is not a
  // candidate is ground here); an image border or an occluder in front says nothing about the
  // run's width.
  bool bounded(int end, int beyond) const {
    if (beyond == kBorder) return false;
    if (beyond == kEmpty) return image_.emptyIsSky;
    if (isCandidate(beyond)) return range(beyond) > range(end) + limit(end);
    return range(beyond) > range(end) - limit(end);
  }

  // Splits one line of entries into runs of linked candidates, joins each run into one object,
  // and marks the points of each run that is bounded at both ends and at most a member wide as
  // slender. A single empty pixel between two linked candidates (a dropout) is bridged. line_
  // holds the line between two sentinels: what lies before its first and after its last entry
  // (the image border, or for a cyclic row its wrap-around).
  void walk() {
    const int* line = line_.data() + 1;  // line[-1] and line[n] are the sentinels
    const int n = static_cast<int>(line_.size()) - 2;
    run_.clear();
    int before = kBorder;  // the entry before the open run
    const auto close = [&](int beyond) {
      if (run_.empty()) return;
      const int first = run_.front(), last = run_.back();
      const float r = 0.5f * (range(first) + range(last));
      const float width = (at(first) - at(last)).norm() + footprint_ * r;
      const float widest = std::max(static_cast<float>(config_.maxMemberWidth), 2.0f * footprint_ * r);
      if (width > widest) {  // wide whatever lies beyond its ends
        for (int i : run_) ++wideDirections_[static_cast<std::size_t>(i)];
      } else if (run_.size() >= 2 && bounded(first, before) && bounded(last, beyond)) {
        // (a lone pixel shows no width: a member must span two to be seen as one)
        for (int i : run_) slender_[static_cast<std::size_t>(i)] = 1;
      }
      run_.clear();
    };
    for (int k = 0; k < n; ++k) {
      const int e = line[k];
      if (isCandidate(e)) {
        if (!run_.empty()) {
          const int last = run_.back();
          const bool adjacent = line[k - 1] == last;
          const int beforeLast = run_.size() > 1 ? run_[run_.size() - 2] : kEmpty;
          const int after = isCandidate(line[k + 1]) ? line[k + 1] : kEmpty;
          if (linked(beforeLast, last, e, after, adjacent ? 1 : 2)) {
            if (joining_) unite(last, e);
            run_.push_back(e);
            continue;
          }
          close(adjacent ? e : kEmpty);
        }
        before = line[k - 1];
        run_.push_back(e);
        continue;
      }
      if (run_.empty()) continue;
      const bool dropout = e == kEmpty && line[k - 1] == run_.back() && isCandidate(line[k + 1]);
      if (!dropout) close(e);
    }
    close(line[n]);
  }

  // Walks every line of the image along d; with `join`, linked neighbours join one object.
  void walkLines(const Direction& d, bool join) {
    footprint_ = static_cast<float>(std::hypot(d.dr * image_.rowStep, d.dc * image_.colStep));
    joining_ = join;
    const int w = image_.width, h = image_.height;
    if (d.dr == 0) {  // rows wrap around 360 deg: each starts at a pixel that is no candidate
      for (int r = 0; r < h; ++r) {
        int start = 0;
        while (start < w && isCandidate(pixel(r, start))) ++start;
        if (start == w) start = 0;  // a full ring of candidates: cut anywhere
        line_.assign(1, pixel(r, start - 1));
        bool any = false;
        for (int k = 0; k < w; ++k) {
          line_.push_back(pixel(r, start + k));
          any = any || isCandidate(line_.back());
        }
        line_.push_back(pixel(r, start));
        if (any) walk();
      }
      return;
    }
    for (int c = 0; c < w; ++c) {  // columns and diagonals, from the top row down
      line_.assign(1, kBorder);
      bool any = false;
      for (int r = 0; r < h; ++r) {
        line_.push_back(pixel(r, c + d.dc * r));
        any = any || isCandidate(line_.back());
      }
      line_.push_back(kBorder);
      if (any) walk();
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
  // beam) are joined when they come within join_distance in 3D: one voxel grid, 26 neighbours,
  // in an open-addressing table (std::unordered_map's nodes cost more than the whole test).
  void joinPiecesInSpace() {
    const float leaf = static_cast<float>(config_.joinDistance);
    const auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
      return (static_cast<std::uint64_t>(x & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(y & 0x1FFFFF) << 21) |
             static_cast<std::uint64_t>(z & 0x1FFFFF);
    };
    std::size_t count = 0;
    for (std::size_t i = 0; i < cloud_.points.size(); ++i) count += candidateHere_[i];
    std::size_t slots = 64;
    while (slots < 2 * count) slots *= 2;
    constexpr std::uint64_t kFree = ~0ull;
    std::vector<std::uint64_t> keys(slots, kFree);
    std::vector<int> holder(slots, -1);
    const auto slotOf = [&](std::uint64_t k) {
      std::size_t s = static_cast<std::size_t>(mix64(k)) & (slots - 1);  // every key bit reaches the slot
      while (keys[s] != kFree && keys[s] != k) s = (s + 1) & (slots - 1);
      return s;
    };
    std::vector<std::array<std::int64_t, 3>> cells;
    for (std::size_t i = 0; i < cloud_.points.size(); ++i) {
      if (!candidateHere_[i]) continue;
      const Eigen::Vector3f& p = cloud_.points[i];
      const std::array<std::int64_t, 3> cell = {static_cast<std::int64_t>(std::floor(p.x() / leaf)),
                                                static_cast<std::int64_t>(std::floor(p.y() / leaf)),
                                                static_cast<std::int64_t>(std::floor(p.z() / leaf))};
      const std::uint64_t k = key(cell[0], cell[1], cell[2]);
      const std::size_t s = slotOf(k);
      if (keys[s] == kFree) {
        keys[s] = k;
        holder[s] = static_cast<int>(i);
        cells.push_back(cell);
      } else {
        unite(holder[s], static_cast<int>(i));
      }
    }
    for (const auto& cell : cells) {
      const int here = holder[slotOf(key(cell[0], cell[1], cell[2]))];
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const std::size_t s = slotOf(key(cell[0] + dx, cell[1] + dy, cell[2] + dz));
            if (keys[s] != kFree) unite(here, holder[s]);
          }
    }
  }

  // An object stays when enough of it is slender, counting only points whose shape was seen:
  // slender (a member-wide run bounded at both ends in some direction) or wide (wider than a
  // member in every direction). A bar filling the view next to the sensor, cut by the edge of
  // the field of view, is neither, so it does not outvote the members seen around it.
  std::vector<std::uint8_t> keepLatticeObjects() {
    const std::size_t n = cloud_.points.size();
    std::vector<int> seen(n, 0), slender(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!isCandidate(static_cast<int>(i))) continue;
      const auto r = static_cast<std::size_t>(root(static_cast<int>(i)));
      const bool isSlender = slender_[i] != 0, isWide = wideDirections_[i] == 4;
      seen[r] += isSlender || isWide;
      slender[r] += isSlender;
    }
    std::vector<std::uint8_t> keep(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!candidate_[i] || !isCandidate(image_.owner[i])) continue;  // its pixel holds something else
      const auto r = static_cast<std::size_t>(root(image_.owner[i]));
      // An object whose shape was nowhere seen cannot be told from a lattice: kept.
      keep[i] = slender[r] >= config_.minSlenderFraction * seen[r];
    }
    return keep;
  }

  const LabelledCloud& cloud_;
  const std::vector<std::uint8_t>& candidate_;
  const ObjectConfig& config_;
  ScanImage image_;
  std::vector<float> range_;
  std::vector<std::uint8_t> candidateHere_;
  std::vector<std::uint8_t> slender_;         // per point: some run through it is slender
  std::vector<std::uint8_t> wideDirections_;  // per point: directions whose run is wider than a member
  std::vector<int> parent_;
  std::vector<int> line_, run_;
  bool joining_ = false;
  float footprint_ = 0;  // pixel footprint per metre of range along the current direction
};

}  // namespace

std::vector<std::uint8_t> latticeObjects(const LabelledCloud& cloud, const ScanGrid& grid,
                                         const std::vector<std::uint8_t>& candidate, const ObjectConfig& config) {
  return LatticeVote(cloud, grid, candidate, config).run();
}

double slenderShare(const LabelledCloud& cloud, const ScanGrid& grid, const std::vector<std::uint8_t>& mask,
                    const ObjectConfig& config) {
  return LatticeVote(cloud, grid, mask, config).slenderShare();
}

}  // namespace trellis::segmenter
