#include "trellis/segmenter/fast/NeighbourSearch.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <pcl/kdtree/kdtree_flann.h>

namespace trellis::segmenter {

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Offset {
  int dr, dc;
  float minAngle;  // lower bound of the angle between the two pixels' rays
};

class RangeImageNeighbours final : public NeighbourSearch {
 public:
  RangeImageNeighbours(const LabelledCloud& cloud, const ScanGrid& grid, const FastConfig& window)
      : points_(cloud.points), width_(grid.columns), height_(grid.rows),
        pixelOf_(grid.organized ? nullptr : grid.pixelOf.data()),
        pointAt_(grid.organized ? nullptr : grid.pointAt.data()),
        // Rays start on the beam-origin ring, not at the frame origin: a pixel pair's distance
        // bound from its angle is off by up to that much (plus a centimetre of round-off).
        originSlack_(static_cast<float>(grid.lidarHeight + grid.beamRadius + 0.01)) {
    const double colDeg = 360.0 / width_;
    nearest_ = offsets(window.nearestHalfDeg, colDeg, grid.rowStep / kDeg, 0.0);
    // A neighbour may be this many column spacings (at the point's range) away in 3D.
    distanceFactor_ = static_cast<float>(window.distanceColumns * colDeg * kDeg);
    minDistance_ = static_cast<float>(window.minDistance);
    // The closest rows bound the angle a pixel pair spans from below, so the early exit of
    // countWithin stays exact; half a pixel is given away for destaggering round-off, a whole one
    // when points were projected (each may sit half a pixel off its pixel's centre).
    radius_ = offsets(window.radiusHalfDeg, colDeg, grid.minRowStep / kDeg, grid.organized ? 0.5 : 1.0);
    if (!grid.organized) {
      // Every point of a pixel, not just the one holding it: the density count of a dense cloud
      // must see the points that share a pixel (over a thousand of a scan's returns do).
      pixelStart_.assign(grid.pointAt.size() + 1, 0);
      for (int pixel : grid.pixelOf)
        if (pixel >= 0) ++pixelStart_[static_cast<std::size_t>(pixel) + 1];
      for (std::size_t q = 1; q < pixelStart_.size(); ++q) pixelStart_[q] += pixelStart_[q - 1];
      pixelPoints_.resize(static_cast<std::size_t>(pixelStart_.back()));
      std::vector<int> fill(pixelStart_.begin(), pixelStart_.end() - 1);
      for (std::size_t i = 0; i < grid.pixelOf.size(); ++i) {
        if (grid.pixelOf[i] < 0) continue;
        int& slot = fill[static_cast<std::size_t>(grid.pixelOf[i])];
        pixelPoints_[static_cast<std::size_t>(slot++)] = static_cast<int>(i);
      }
    }
    ranges_.resize(points_.size());
    xs_.resize(points_.size());
    ys_.resize(points_.size());
    zs_.resize(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) {
      ranges_[i] = points_[i].norm();
      xs_[i] = points_[i].x();
      ys_[i] = points_[i].y();
      zs_[i] = points_[i].z();
    }
    dist2_.resize(nearest_.size());
    for (const Offset& o : nearest_) {
      nearestRows_ = std::max(nearestRows_, std::abs(o.dr));
      nearestCols_ = std::max(nearestCols_, std::abs(o.dc));
      nearestDelta_.push_back(o.dr * width_ + o.dc);
    }
  }

  // The first k masked pixels in order of angle from pixel i (a fixed spiral over the window)
  // that pass the 3D distance check, no full selection: on a surface the angular order is close
  // to the 3D order, and the distance check drops pixels across depth edges, which a kNN search
  // never picks while nearer points exist. The `sorted` nearest of them are then put first by 3D
  // distance (region growing with exact_neighbours; ~5 ms more per cloud), the rest stay in
  // spiral order.
  int nearest(int i, const std::uint8_t* mask, int k, int* out, int sorted) override {
    const int pixel = pixelOf(i);
    const int r = pixel / width_, c = pixel % width_;
    const float px = xs_[static_cast<std::size_t>(i)], py = ys_[static_cast<std::size_t>(i)],
                pz = zs_[static_cast<std::size_t>(i)];
    const float limit = std::max(minDistance_, distanceFactor_ * ranges_[static_cast<std::size_t>(i)]);
    const float limit2 = limit * limit;
    int n = 0;
    const auto consider = [&](int at) {
      const int j = pointAt(at);
      if (j < 0 || !mask[j]) return false;
      const float dx = xs_[static_cast<std::size_t>(j)] - px, dy = ys_[static_cast<std::size_t>(j)] - py,
                  dz = zs_[static_cast<std::size_t>(j)] - pz;
      if (dx * dx + dy * dy + dz * dz > limit2) return false;
      dist2_[static_cast<std::size_t>(n)] = dx * dx + dy * dy + dz * dz;
      out[n++] = j;
      return n >= k;
    };
    if (r >= nearestRows_ && r < height_ - nearestRows_ && c >= nearestCols_ && c < width_ - nearestCols_) {
      for (const int delta : nearestDelta_)  // interior: no bounds, no wrap
        if (consider(pixel + delta)) break;
    } else {
      for (const Offset& o : nearest_) {
        const int rr = r + o.dr;
        if (rr < 0 || rr >= height_) continue;
        int cc = c + o.dc;
        cc += cc < 0 ? width_ : (cc >= width_ ? -width_ : 0);
        if (consider(rr * width_ + cc)) break;
      }
    }
    moveNearestFirst(out, n, std::min(sorted, n));
    return n;
  }

  // Puts the `head` nearest (by 3D distance) of out[0..n) first, in order: an insertion pass,
  // since head (region growing's 10) and n (normals' 30) are small.
  void moveNearestFirst(int* out, int n, int head) {
    if (head <= 0) return;
    float* d = dist2_.data();
    for (int a = 1; a < n; ++a) {
      if (a >= head && !(d[a] < d[head - 1])) continue;  // not among the nearest so far
      const float key = d[a];
      const int id = out[a];
      if (a >= head) {  // the displaced last of the head takes slot a: the set of ids is kept
        d[a] = d[head - 1];
        out[a] = out[head - 1];
      }
      int b = std::min(a, head - 1);
      for (; b > 0 && d[b - 1] > key; --b) {
        d[b] = d[b - 1];
        out[b] = out[b - 1];
      }
      d[b] = key;
      out[b] = id;
    }
  }

  int countWithin(int i, const std::uint8_t* mask, float radius, int enough) override {
    const int pixel = pixelOf(i);
    const int r = pixel / width_, c = pixel % width_;
    const Eigen::Vector3f p = points_[static_cast<std::size_t>(i)];
    const float range = ranges_[static_cast<std::size_t>(i)];
    const float r2 = radius * radius;
    int count = 0;
    // Offsets run in order of their angular lower bound: once range * sin(bound) exceeds the
    // radius, no later pixel can be within it.
    for (const Offset& o : radius_) {
      if (range * std::sin(o.minAngle) > radius + originSlack_) break;
      const int rr = r + o.dr;
      if (rr < 0 || rr >= height_) continue;
      int cc = c + o.dc;
      cc += cc < 0 ? width_ : (cc >= width_ ? -width_ : 0);
      const int pixelAt = rr * width_ + cc;
      if (pixelStart_.empty()) {
        const int j = pixelAt;
        if (j == i || !mask[j]) continue;
        if ((points_[static_cast<std::size_t>(j)] - p).squaredNorm() <= r2 && ++count >= enough) break;
      } else {
        const auto at = static_cast<std::size_t>(pixelAt);
        for (int m = pixelStart_[at]; m < pixelStart_[at + 1]; ++m) {
          const int j = pixelPoints_[static_cast<std::size_t>(m)];
          if (j == i || !mask[j]) continue;
          if ((points_[static_cast<std::size_t>(j)] - p).squaredNorm() <= r2 && ++count >= enough) return count;
        }
      }
    }
    return count;
  }

 private:
  // Organized scans are their own grid; a dense cloud's points sit in the pixels it was projected
  // onto (the nearest point holds a shared pixel).
  int pixelOf(int point) const { return pixelOf_ ? pixelOf_[point] : point; }
  int pointAt(int pixel) const { return pointAt_ ? pointAt_[pixel] : pixel; }

  // The window's pixel offsets in order of angle: the nominal one (slack 0, for the spiral order),
  // or the smallest a pixel pair can span when each point may be `slack` pixels off (for early
  // exits).
  std::vector<Offset> offsets(double halfDeg, double colDeg, double rowDeg, double slack) const {
    const int halfRows = std::max(1, static_cast<int>(std::lround(halfDeg / rowDeg)));
    const int halfCols = std::min(width_ / 2 - 1,
                                  std::max(1, static_cast<int>(std::lround(halfDeg / colDeg))));
    std::vector<Offset> list;
    for (int dr = -halfRows; dr <= halfRows; ++dr)
      for (int dc = -halfCols; dc <= halfCols; ++dc) {
        const double a = std::max(0.0, std::abs(dr) - slack) * rowDeg;
        const double b = std::max(0.0, std::abs(dc) - slack) * colDeg;
        list.push_back({dr, dc, static_cast<float>(std::min(89.0, std::hypot(a, b)) * kDeg)});
      }
    std::stable_sort(list.begin(), list.end(),
                     [](const Offset& x, const Offset& y) { return x.minAngle < y.minAngle; });
    return list;
  }

  const std::vector<Eigen::Vector3f>& points_;
  int width_, height_;
  const int* pixelOf_;  // null when organized (identity)
  const int* pointAt_;
  std::vector<Offset> nearest_, radius_;
  std::vector<float> ranges_, xs_, ys_, zs_;  // structure of arrays for the hot loops
  float originSlack_;
  float distanceFactor_ = 0, minDistance_ = 0;
  std::vector<float> dist2_;  // squared distances of the current nearest() answer
  std::vector<int> nearestDelta_;
  int nearestRows_ = 0, nearestCols_ = 0;
  std::vector<int> pixelStart_, pixelPoints_;  // dense clouds: each pixel's points (empty: organized)
};

class KdTreeNeighbours final : public NeighbourSearch {
 public:
  explicit KdTreeNeighbours(const LabelledCloud& cloud) : tree_(false) {
    auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    local_.assign(cloud.points.size(), -1);
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      if (!cloud.hasReturn(i)) continue;
      local_[i] = static_cast<int>(origin_.size());
      origin_.push_back(static_cast<int>(i));
      const Eigen::Vector3f& p = cloud.points[i];
      xyz->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
    if (!xyz->empty()) tree_.setInputCloud(xyz);
  }

  int nearest(int i, const std::uint8_t* mask, int k, int* out, int sorted) override {
    const int total = static_cast<int>(origin_.size());
    // Grow the query until k masked points are found (subsets are mostly spatially coherent).
    for (int query = std::min(k, total);; query = std::min(2 * query, total)) {
      tree_.nearestKSearch(local_[static_cast<std::size_t>(i)], query, ids_, d2_);
      int n = 0;
      for (int id : ids_) {  // FLANN answers nearest first, so every prefix is sorted
        const int j = origin_[static_cast<std::size_t>(id)];
        if (mask[j] && n < k) out[n++] = j;
      }
      (void)sorted;
      if (n >= k || query >= total) return n;
    }
  }

  int countWithin(int i, const std::uint8_t* mask, float radius, int enough) override {
    tree_.radiusSearch(local_[static_cast<std::size_t>(i)], radius, ids_, d2_);
    int count = 0;
    for (int id : ids_) {
      const int j = origin_[static_cast<std::size_t>(id)];
      if (j != i && mask[j] && ++count >= enough) break;
    }
    return count;
  }

 private:
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
  std::vector<int> local_, origin_;
  std::vector<int> ids_;
  std::vector<float> d2_;
};

}  // namespace

std::unique_ptr<NeighbourSearch> makeRangeImageNeighbours(const LabelledCloud& cloud, const ScanGrid& grid,
                                                          const FastConfig& window) {
  return std::make_unique<RangeImageNeighbours>(cloud, grid, window);
}

std::unique_ptr<NeighbourSearch> makeKdTreeNeighbours(const LabelledCloud& cloud) {
  return std::make_unique<KdTreeNeighbours>(cloud);
}

}  // namespace trellis::segmenter
