#include "trellis/segmenter/fast/ExactKnn.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace trellis::segmenter {

namespace {

// Tile size in pixels: small enough that a box is not much bigger than the points it holds (on
// ground seen at a grazing angle a few rows already span metres), large enough that most of a
// search is distances, not box tests. On eval_reticular 8 x 4 and 4 x 8 were fastest, 4 x 4 3 %
// and 2 x 4 or 4 x 2 10-20 % slower.
constexpr int kTileRows = 8;
constexpr int kTileColumns = 4;
// A point whose azimuth is further than this many columns from its column's (nowhere in a lidar
// scan: the beam-origin ring moves a point at 0.16 m from the axis by 8 columns of a 512-column
// scan) is a stray, checked by every query, so it cannot widen every query's sector.
constexpr double kStrayColumns = 8.0;
// Angles and sines are compared with this much room for float round-off.
constexpr float kAngleSlack = 1e-5f;
// A new cache holds the points within this many times the expected k-th distance, so that the
// next queries (neighbouring pixels) find their k nearest in it.
constexpr float kCacheMargin = 1.75f;
// A cache of more than this many times k points (a sparse neighbourhood: the search had to grow
// far) is not reused: scanning it for every next query would cost more than a new search.
constexpr std::size_t kReuseCache = 16;

std::uint32_t floatBits(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  return u;
}

float bitsFloat(std::uint32_t u) {
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}

// Squared distance as FLANN's L2 adds it up (x, y, z in that order), so that equal inputs give the
// kd-tree's own float and its order.
float distance2(float ax, float ay, float az, float bx, float by, float bz) {
  const float dx = ax - bx, dy = ay - by, dz = az - bz;
  return dx * dx + dy * dy + dz * dz;
}

float distance2(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return distance2(a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
}

}  // namespace

void ExactKnn::index(const std::vector<Eigen::Vector3f>& points, const ScanGrid& grid, const std::vector<int>& ids) {
  points_ = &points;
  pixelOf_ = grid.organized ? nullptr : grid.pixelOf.data();
  columns_ = grid.columns;
  rows_ = grid.rows;
  colStep_ = 2.0 * M_PI / columns_;
  tilesX_ = (columns_ + kTileColumns - 1) / kTileColumns;
  tilesY_ = (rows_ + kTileRows - 1) / kTileRows;
  originZ_ = static_cast<float>(grid.lidarHeight);
  size_ = ids.size();
  const auto pixelOf = [&](int i) { return pixelOf_ ? pixelOf_[i] : i; };

  // The columns' azimuths, phase_ + sign_ * c * colStep_, from the points: the circular mean of
  // each point's azimuth less its column's angle, for the direction the columns turn in that
  // agrees best (scans turn either way).
  std::vector<double>& turnCos = turnCos_;
  std::vector<double>& turnSin = turnSin_;
  turnCos.resize(static_cast<std::size_t>(columns_));
  turnSin.resize(static_cast<std::size_t>(columns_));
  for (int c = 0; c < columns_; ++c) {
    turnCos[static_cast<std::size_t>(c)] = std::cos(c * colStep_);
    turnSin[static_cast<std::size_t>(c)] = std::sin(c * colStep_);
  }
  double plus[2] = {0, 0}, minus[2] = {0, 0};
  for (int i : ids) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
    const double rho = std::sqrt(static_cast<double>(p.x()) * p.x() + static_cast<double>(p.y()) * p.y());
    if (!(rho > 0)) continue;
    const double ux = p.x() / rho, uy = p.y() / rho;
    const auto c = static_cast<std::size_t>(pixelOf(i) % columns_);
    plus[0] += ux * turnCos[c] + uy * turnSin[c];
    plus[1] += uy * turnCos[c] - ux * turnSin[c];
    minus[0] += ux * turnCos[c] - uy * turnSin[c];
    minus[1] += uy * turnCos[c] + ux * turnSin[c];
  }
  sign_ = std::hypot(plus[0], plus[1]) >= std::hypot(minus[0], minus[1]) ? 1 : -1;
  phase_ = sign_ > 0 ? std::atan2(plus[1], plus[0]) : std::atan2(minus[1], minus[0]);
  columnCos_.resize(static_cast<std::size_t>(columns_));
  columnSin_.resize(static_cast<std::size_t>(columns_));
  for (int c = 0; c < columns_; ++c) {
    const double a = phase_ + sign_ * c * colStep_;
    columnCos_[static_cast<std::size_t>(c)] = static_cast<float>(std::cos(a));
    columnSin_[static_cast<std::size_t>(c)] = static_cast<float>(std::sin(a));
  }

  // Bucket the subset by tile, strays aside: a counting sort by tile and, within a tile, by a
  // snake down and up its columns, so that consecutive queries are neighbouring pixels (also
  // from one tile to the next) and mostly find their neighbours in the previous one's cache.
  const float strayCos = static_cast<float>(std::cos(kStrayColumns * colStep_));
  const std::size_t tiles = static_cast<std::size_t>(tilesX_) * static_cast<std::size_t>(tilesY_);
  constexpr int kCells = kTileRows * kTileColumns;
  const std::size_t cells = tiles * kCells;
  cellStart_.assign(cells + 1, 0);
  stray_.assign(points.size(), 0);
  strayIds_.clear();
  cellOf_.resize(size_);
  for (std::size_t m = 0; m < size_; ++m) {
    const int i = ids[m];
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
    const int pixel = pixelOf(i);
    const int row = pixel / columns_, column = pixel % columns_;
    const float rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    const float deviationCos =
        (p.x() * columnCos_[static_cast<std::size_t>(column)] + p.y() * columnSin_[static_cast<std::size_t>(column)]) / rho;
    if (!(rho > 0) || !(deviationCos >= strayCos)) {
      stray_[static_cast<std::size_t>(i)] = 1;
      strayIds_.push_back(i);
      cellOf_[m] = -1;
      continue;
    }
    const int across = column % kTileColumns, down = row % kTileRows;
    const int cell = ((row / kTileRows) * tilesX_ + column / kTileColumns) * kCells + across * kTileRows +
                     (across % 2 ? kTileRows - 1 - down : down);
    cellOf_[m] = cell;
    ++cellStart_[static_cast<std::size_t>(cell) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  tileStart_.resize(tiles + 1);
  for (std::size_t t = 0; t <= tiles; ++t) tileStart_[t] = cellStart_[t * kCells];
  const std::size_t tiled = static_cast<std::size_t>(tileStart_[tiles]);
  ids_.resize(tiled);
  for (std::size_t m = 0; m < size_; ++m) {
    const int cell = cellOf_[m];
    if (cell >= 0) ids_[static_cast<std::size_t>(cellStart_[static_cast<std::size_t>(cell)]++)] = ids[m];
  }
  order_.assign(ids_.begin(), ids_.end());
  order_.insert(order_.end(), strayIds_.begin(), strayIds_.end());

  // Per tile its box; per tile row the sines of elevation it holds; per tile column how far its
  // points' azimuths stray from their columns'.
  xs_.resize(tiled);
  ys_.resize(tiled);
  zs_.resize(tiled);
  boxes_.resize(tiles);
  const float inf = std::numeric_limits<float>::infinity();
  rowLo_.assign(static_cast<std::size_t>(tilesY_), inf);
  rowHi_.assign(static_cast<std::size_t>(tilesY_), -inf);
  std::vector<float>& minCos = columnSlack_;
  minCos.assign(static_cast<std::size_t>(tilesX_), 1.0f);
  for (std::size_t t = 0; t < tiles; ++t) {
    Box& box = boxes_[t];
    box = {{inf, inf, inf}, {-inf, -inf, -inf}};
    const std::size_t row = t / static_cast<std::size_t>(tilesX_), tileColumn = t % static_cast<std::size_t>(tilesX_);
    for (auto e = static_cast<std::size_t>(tileStart_[t]); e < static_cast<std::size_t>(tileStart_[t + 1]); ++e) {
      const int i = ids_[e];
      const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
      xs_[e] = p.x();
      ys_[e] = p.y();
      zs_[e] = p.z();
      for (int a = 0; a < 3; ++a) {
        box.lo[a] = std::min(box.lo[a], p[a]);
        box.hi[a] = std::max(box.hi[a], p[a]);
      }
      const float dz = p.z() - originZ_;
      const float rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
      const float sine = dz / std::sqrt(rho * rho + dz * dz);
      rowLo_[row] = std::min(rowLo_[row], sine);
      rowHi_[row] = std::max(rowHi_[row], sine);
      const auto column = static_cast<std::size_t>(pixelOf(i) % columns_);
      minCos[tileColumn] = std::min(minCos[tileColumn], (p.x() * columnCos_[column] + p.y() * columnSin_[column]) / rho);
    }
  }
  maxColumnSlack_ = 0;
  for (float& slack : columnSlack_) {
    slack = std::acos(std::clamp(slack, -1.0f, 1.0f)) + kAngleSlack;
    maxColumnSlack_ = std::max(maxColumnSlack_, slack);
  }
  upLo_.resize(static_cast<std::size_t>(tilesY_));
  upHi_.resize(static_cast<std::size_t>(tilesY_));
  downLo_.resize(static_cast<std::size_t>(tilesY_));
  downHi_.resize(static_cast<std::size_t>(tilesY_));
  for (std::size_t r = 0; r < static_cast<std::size_t>(tilesY_); ++r) {
    upLo_[r] = r > 0 ? std::min(upLo_[r - 1], rowLo_[r]) : rowLo_[r];
    upHi_[r] = r > 0 ? std::max(upHi_[r - 1], rowHi_[r]) : rowHi_[r];
  }
  for (std::size_t r = static_cast<std::size_t>(tilesY_); r-- > 0;) {
    const bool last = r + 1 == static_cast<std::size_t>(tilesY_);
    downLo_[r] = last ? rowLo_[r] : std::min(downLo_[r + 1], rowLo_[r]);
    downHi_[r] = last ? rowHi_[r] : std::max(downHi_[r + 1], rowHi_[r]);
  }
  keys_.resize(size_ + 1);  // the scan loops write one slot past the last accepted entry
  cacheX_.resize(size_ + 1);
  cacheY_.resize(size_ + 1);
  cacheZ_.resize(size_ + 1);
  cacheIds_.resize(size_ + 1);
  cacheD2_.resize(size_ + 1);
  keyBucket_.resize(size_ + 1);
  bucketStart_.resize(4096 + 1);
  sorted_.resize(size_ + 1);
  cacheSize_ = 0;
  previousKth_ = 0;
  eligibleColumns_.resize(static_cast<std::size_t>(tilesX_));
}

void ExactKnn::cache(std::size_t slot, int j, float d2) {
  const Eigen::Vector3f& q = (*points_)[static_cast<std::size_t>(j)];
  cacheD2_[slot] = d2;
  cacheX_[slot] = q.x();
  cacheY_[slot] = q.y();
  cacheZ_[slot] = q.z();
  cacheIds_[slot] = j;
}

std::size_t ExactKnn::collectAll(int i, float radius2) {
  const Eigen::Vector3f& p = (*points_)[static_cast<std::size_t>(i)];
  std::size_t n = 0;
  for (int j : order_) {
    const float d2 = distance2((*points_)[static_cast<std::size_t>(j)], p);
    if (d2 <= radius2) cache(n++, j, d2);
  }
  return n;
}

std::size_t ExactKnn::collect(int i, float radius) {
  const Eigen::Vector3f& p = (*points_)[static_cast<std::size_t>(i)];
  const float px = p.x(), py = p.y(), pz = p.z();
  const float radius2 = radius * radius;
  const float dz = pz - originZ_;
  const float rho = std::sqrt(px * px + py * py);
  const float range = std::sqrt(rho * rho + dz * dz);
  if (!(radius < range * (1 - kAngleSlack))) return collectAll(i, radius2);  // the ball holds O

  // Elevation: sin(e -+ a) of the cone around p, a = asin(radius / range); past a pole, the pole.
  const float sinA = radius / range, cosA = std::sqrt(1 - sinA * sinA);
  const float sinE = dz / range, cosE = rho / range;
  const float lo = cosE * cosA + sinE * sinA < 0 ? -2.0f : sinE * cosA - cosE * sinA - kAngleSlack;
  const float hi = cosE * cosA - sinE * sinA < 0 ? 2.0f : sinE * cosA + cosE * sinA + kAngleSlack;

  // Azimuth: tile columns whose points may lie within asin(radius / rho) of p's azimuth (tan is
  // a cheap upper bound of asin), each column's points within its slack of the column's angle.
  const int pixel = pixelOf_ ? pixelOf_[i] : i;
  const int row = pixel / columns_, column = pixel % columns_;
  const int ownTile = column / kTileColumns;
  int eligible = 0;
  const bool everyColumn = !(radius < rho * (1 - kAngleSlack)) || stray_[static_cast<std::size_t>(i)];
  if (everyColumn) {
    for (int t = 0; t < tilesX_; ++t) eligibleColumns_[static_cast<std::size_t>(eligible++)] = t;
  } else {
    // Capped at 90 degrees (asin's largest), so that no tile column is nearer the other way round
    // than the side it is looked at from says.
    const float sinAz = radius / rho;
    const double reach = std::min(static_cast<double>(sinAz / std::sqrt(1 - sinAz * sinAz)), M_PI / 2) +
                         columnSlack_[static_cast<std::size_t>(ownTile)];
    eligibleColumns_[static_cast<std::size_t>(eligible++)] = ownTile;
    int right = 0;  // tile columns looked at on each side; together at most tilesX_ - 1
    for (int m = 1; m < tilesX_; ++m, ++right) {
      const int t = (ownTile + m) % tilesX_;
      const double gap = ((t * kTileColumns - column + columns_) % columns_) * colStep_;
      if (gap - maxColumnSlack_ > reach) break;
      if (gap - columnSlack_[static_cast<std::size_t>(t)] <= reach) eligibleColumns_[static_cast<std::size_t>(eligible++)] = t;
    }
    for (int m = 1; m < tilesX_ - right; ++m) {
      const int t = (ownTile - m + tilesX_) % tilesX_;
      const int last = std::min(t * kTileColumns + kTileColumns - 1, columns_ - 1);
      const double gap = ((column - last + columns_) % columns_) * colStep_;
      if (gap - maxColumnSlack_ > reach) break;
      if (gap - columnSlack_[static_cast<std::size_t>(t)] <= reach) eligibleColumns_[static_cast<std::size_t>(eligible++)] = t;
    }
  }

  std::size_t n = 0;
  const float boxRadius2 = radius2 * (1 + 4 * kAngleSlack);  // a box is never cut on round-off
  const auto scanTileRow = [&](int tileRow) {
    for (int e = 0; e < eligible; ++e) {
      const auto t = static_cast<std::size_t>(tileRow * tilesX_ + eligibleColumns_[static_cast<std::size_t>(e)]);
      const auto begin = static_cast<std::size_t>(tileStart_[t]), end = static_cast<std::size_t>(tileStart_[t + 1]);
      if (begin == end) continue;
      const Box& b = boxes_[t];
      const float bx = std::max({b.lo[0] - px, px - b.hi[0], 0.0f});
      const float by = std::max({b.lo[1] - py, py - b.hi[1], 0.0f});
      const float bz = std::max({b.lo[2] - pz, pz - b.hi[2], 0.0f});
      if (bx * bx + by * by + bz * bz > boxRadius2) continue;
      for (std::size_t j = begin; j < end; ++j) {
        const float d2 = distance2(xs_[j], ys_[j], zs_[j], px, py, pz);
        cacheD2_[n] = d2;
        cacheX_[n] = xs_[j];
        cacheY_[n] = ys_[j];
        cacheZ_[n] = zs_[j];
        cacheIds_[n] = ids_[j];
        n += d2 <= radius2;
      }
    }
  };
  const int ownRow = std::min(row / kTileRows, tilesY_ - 1);
  for (int r = ownRow; r >= 0; --r) {
    const auto u = static_cast<std::size_t>(r);
    if (upHi_[u] < lo || upLo_[u] > hi) break;  // no tile row from here on reaches the cone
    if (rowHi_[u] < lo || rowLo_[u] > hi) continue;
    scanTileRow(r);
  }
  for (int r = ownRow + 1; r < tilesY_; ++r) {
    const auto u = static_cast<std::size_t>(r);
    if (downHi_[u] < lo || downLo_[u] > hi) break;
    if (rowHi_[u] < lo || rowLo_[u] > hi) continue;
    scanTileRow(r);
  }
  for (int j : strayIds_) {
    const float d2 = distance2((*points_)[static_cast<std::size_t>(j)], p);
    if (d2 <= radius2) cache(n++, j, d2);
  }
  return n;
}

// The cached points within sqrt(cover2) of p as keys (squared distance bits << 32 | index); when
// there are at least `head` of them, the `head` nearest first and in order. Returns how many.
std::size_t ExactKnn::answer(const Eigen::Vector3f& p, float cover2, std::size_t head) {
  const float px = p.x(), py = p.y(), pz = p.z();
  float* d2s = cacheD2_.data();
  for (std::size_t j = 0; j < cacheSize_; ++j) d2s[j] = distance2(cacheX_[j], cacheY_[j], cacheZ_[j], px, py, pz);
  return answerCached(cover2, head);
}

// As answer, for the point whose squared distances cacheD2_ holds (the cache's centre, or the
// point answer() just measured).
std::size_t ExactKnn::answerCached(float cover2, std::size_t head) {
  std::size_t m = 0;
  for (std::size_t j = 0; j < cacheSize_; ++j) {
    keys_[m] = static_cast<std::uint64_t>(floatBits(cacheD2_[j])) << 32 | static_cast<std::uint32_t>(cacheIds_[j]);
    m += cacheD2_[j] <= cover2;
  }
  if (m >= head && head > 0) sortHead(m, head, cover2);
  return m;
}

// Puts the `head` smallest of keys_[0..n) first, in order (all squared distances <= farthest2).
// A comparison sort of a few dozen random keys is bound by branch mispredictions (it was half the
// search), so the keys are bucketed by squared distance first - within a radius over a surface
// squared distances are close to uniform, so most buckets hold one key or none - and an
// insertion sort of the head has little left to do.
void ExactKnn::sortHead(std::size_t n, std::size_t head, float farthest2) {
  int buckets = 64;  // a key or two per bucket
  while (static_cast<std::size_t>(buckets) < n && buckets < 4096) buckets *= 2;
  const float scale = farthest2 > 0 ? static_cast<float>(buckets) / farthest2 : 0.0f;
  const float top = static_cast<float>(buckets - 1);
  const auto bucketOf = [&](std::uint64_t key) {  // int conversions: no branch, unlike size_t's
    return static_cast<std::uint32_t>(static_cast<int>(std::min(bitsFloat(static_cast<std::uint32_t>(key >> 32)) * scale, top)));
  };
  std::uint32_t* start = bucketStart_.data();
  std::fill(start, start + buckets + 1, 0u);
  for (std::size_t m = 0; m < n; ++m) {
    const std::uint32_t b = bucketOf(keys_[m]);
    keyBucket_[m] = b;
    ++start[b + 1];
  }
  for (int b = 0; b < buckets; ++b) start[b + 1] += start[b];
  for (std::size_t m = 0; m < n; ++m) sorted_[start[keyBucket_[m]]++] = keys_[m];
  // Buckets are ordered: sorting the head and the rest of the bucket it ends in is enough (the
  // scatter left each bucket's start at its end).
  const std::size_t end = head < n ? start[bucketOf(sorted_[head - 1])] : n;
  for (std::size_t a = 1; a < end; ++a) {
    const std::uint64_t key = sorted_[a];
    std::size_t b = a;
    for (; b > 0 && sorted_[b - 1] > key; --b) sorted_[b] = sorted_[b - 1];
    sorted_[b] = key;
  }
  std::copy(sorted_.begin(), sorted_.begin() + static_cast<std::ptrdiff_t>(head), keys_.begin());
}

int ExactKnn::nearest(int i, int k, int* out) {
  if (size_ == 0 || k <= 0) return 0;
  const auto want = static_cast<std::size_t>(k);
  const Eigen::Vector3f& p = (*points_)[static_cast<std::size_t>(i)];
  std::size_t m = 0;
  bool answered = false;
  if (size_ <= want) {  // the whole subset, in order
    cacheSize_ = collectAll(i, std::numeric_limits<float>::infinity());
    m = answerCached(std::numeric_limits<float>::infinity(), size_);
    cacheSize_ = 0;
    answered = true;
  } else if (cacheSize_ > 0 && cacheSize_ <= kReuseCache * want) {
    // The cache holds every subset point within cacheRadius_ of cacheCentre_, so every one
    // within `cover` of p (less a little for round-off); when k of them are, they are p's k
    // nearest. Only those that can be are sorted: the ones within the previous query's k-th
    // distance plus the step between the two, where that query's k nearest are.
    const float cover = cacheRadius_ * (1 - 4 * kAngleSlack) - (p - cacheCentre_).norm() * (1 + 4 * kAngleSlack);
    const float sure = previousKth_ > 0 && k <= previousK_
                           ? (previousKth_ + (p - previousPoint_).norm()) * (1 + 4 * kAngleSlack)
                           : std::numeric_limits<float>::infinity();
    const float within = std::min(sure, cover);
    if (within > 0) {
      m = answer(p, within * within, want);
      answered = m >= want;
    }
  }
  if (!answered) {
    // A new cache around p, its radius a margin over the k-th distance expected here: the
    // previous query's, scaled by range across a depth edge; doubled until it holds k points.
    const float range = (p - Eigen::Vector3f(0, 0, originZ_)).norm();
    float radius = std::max(1e-3f, range * static_cast<float>(colStep_) * std::sqrt(static_cast<float>(k)));
    if (previousKth_ > 0) {
      const float step = (p - previousPoint_).norm();
      const float previousRange = (previousPoint_ - Eigen::Vector3f(0, 0, originZ_)).norm();
      radius = step <= previousKth_ ? previousKth_ : previousKth_ * range / std::max(previousRange, 1e-3f);
      radius = std::max(1e-4f, radius);
    }
    // The margin stays short of the ball holding O, which only a search of everything answers.
    radius = std::max(radius, std::min(kCacheMargin * radius, 0.9f * range));
    for (;;) {
      cacheSize_ = collect(i, radius);
      cacheCentre_ = p;
      cacheRadius_ = radius;
      m = answerCached(radius * radius, want);
      if (m >= want) break;
      radius *= 2;
    }
  }
  const std::size_t found = std::min(m, want);
  for (std::size_t a = 0; a < found; ++a) out[a] = static_cast<int>(keys_[a] & 0xFFFFFFFFu);
  previousPoint_ = p;
  previousK_ = k;
  previousKth_ = found == want ? std::sqrt(bitsFloat(static_cast<std::uint32_t>(keys_[found - 1] >> 32))) : 0.0f;
  return static_cast<int>(found);
}

}  // namespace trellis::segmenter
