#include "trellis/segmenter/LatticeObjects.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "trellis/core/Rng.hpp"
#include "trellis/segmenter/CellIndex.hpp"
#include "trellis/segmenter/ClusterShape.hpp"

namespace trellis::segmenter {

namespace {

struct Direction {
  int dr, dc;
};
constexpr Direction kDirections[4] = {{0, 1}, {1, 0}, {1, 1}, {1, -1}};

// Line entries besides point indices.
constexpr int kEmpty = -1;   // no return
constexpr int kBorder = -2;  // beyond the image's top or bottom row
constexpr float kGrazingFootprints = 20.0f;
// Straightness of a scan column on a plane (markFlat): within a few range-noise sigmas (OS1:
// 8 mm) of a chord reaching half a metre to one side.
constexpr float kFlatTolerance = 0.015f;  // m
constexpr float kFlatReach = 0.5f;       // m
// A face must hold this many points of a run to show it is flat (showsCorner): two bound a line,
// the third tests it.
constexpr std::size_t kFacePoints = 3;
// ...and the two faces turn at least this much at the corner (a box's or an I-beam's: 90 deg;
// half of it, so a cut across the member at a slant still shows it; one flat face: 0).
constexpr float kCornerTurn = static_cast<float>(M_PI / 4);
// A lattice's widest flat patch is a joint or gusset, about a member width squared (0.4 m
// members: 0.16-0.3 m^2); a deck, wall, abutment or panel is bigger than this.
constexpr double kSurfaceArea = 1.0;  // m^2
// A flat patch smaller than that is a *flat board* when it is bigger than any node of members
// meeting in one plane and spreads both ways beyond a member's section (rejectLoneMembers'
// sqrt(2) x max_member_width): a box's face, a board, a slab or a lamp fixed to the members. It is
// not structure, as a sheet (markSheets): its object and the vote are unchanged (made a surface,
// its removal from the vote and its fringe cost spaceframe_roof and warehouse_howe FP).
// jointArea: two member faces max_member_width wide crossing in one plane over the 0.9 m
// neighbourhood (3 join cells) markSheets looks at - a beam's web framing into a column's flange:
// 2 x 0.4 x 0.9 - 0.4^2 = 0.56 m^2 at 0.4 m. A member's own flat face of any area (a web or a
// flange seen face-on) lies within its section of one line.
double jointArea(const ObjectConfig& config) {
  const double w = config.maxMemberWidth, reach = 3.0 * config.joinDistance;
  return 2.0 * w * reach - w * w;
}
// ...and nearly all flat: a crown of flat facets (a low-poly tree) still bends between them.
constexpr double kSurfaceFlatShare = 0.8;
// A surface's fringe (markFringe): about a member width from it.
constexpr float kFringe = 0.1f;  // m
// A neighbourhood (splitFailedObjects) decides only on this many seen points: a 0.9 m cube holds
// that many points of a 0.1 m member only within about 4 m of the sensor, where the scan resolves
// a member from a crown's edge; further out a few pixels of a crown's rim would look slender.
constexpr int kNeighbourhoodEvidence = 40;  // points
// A wide patch at least half of whose points spread like a sheet (markSheets) is carried, not
// built of members: the same share as the vote.
constexpr double kSheetShare = 0.5;

// The first and second moments of a set of points, for the width of the strip they spread over
// across their main axis: sqrt(12 x lambda1), the width of a uniform strip with the points' middle
// principal variance (markSheets, findSurfaces).
struct PointMoments {
  double n = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  void add(const Eigen::Vector3f& p) {
    const Eigen::Vector3d x = p.cast<double>();
    n += 1;
    sum += x;
    outer += x * x.transpose();
  }
  void add(const PointMoments& m) {
    n += m.n;
    sum += m.sum;
    outer += m.outer;
  }
  double spread() const {
    if (n < 1) return 0.0;
    const Eigen::Vector3d mean = sum / n;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(outer / n - mean * mean.transpose(), Eigen::EigenvaluesOnly);
    return std::sqrt(12.0 * std::max(solver.eigenvalues()[1], 0.0));
  }
};

// 3D cells of side `leaf`, keyed for an open-addressing table (21 bits per axis).
using Cell = std::array<std::int64_t, 3>;
Cell cellOf(const Eigen::Vector3f& p, float leaf) {
  return {cellIndex(p.x() / leaf), cellIndex(p.y() / leaf), cellIndex(p.z() / leaf)};
}
std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (static_cast<std::uint64_t>(x & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(y & 0x1FFFFF) << 21) |
         static_cast<std::uint64_t>(z & 0x1FFFFF);
}
std::uint64_t cellKey(const Cell& c) { return cellKey(c[0], c[1], c[2]); }

// A set of cells in an open-addressing table (std::unordered_map's nodes cost more than the
// whole object test), each holding one point index.
class CellTable {
 public:
  static constexpr std::uint64_t kFree = ~0ull;
  explicit CellTable(std::size_t cells) {
    std::size_t slots = 64;
    while (slots < 2 * cells) slots *= 2;
    keys_.assign(slots, kFree);
    holder_.assign(slots, -1);
  }
  // The slot of key k: where it is, or the free slot where it would go.
  std::size_t slotOf(std::uint64_t k) const {
    const std::size_t mask = keys_.size() - 1;
    std::size_t s = static_cast<std::size_t>(mix64(k)) & mask;  // every key bit reaches the slot
    while (keys_[s] != kFree && keys_[s] != k) s = (s + 1) & mask;
    return s;
  }
  bool holds(std::size_t slot) const { return keys_[slot] != kFree; }
  int holder(std::size_t slot) const { return holder_[slot]; }
  void put(std::size_t slot, std::uint64_t k, int point) {
    keys_[slot] = k;
    holder_[slot] = point;
  }

 private:
  std::vector<std::uint64_t> keys_;
  std::vector<int> holder_;
};

// The 13 neighbours of a cell on one side of it: with the other 13 they make the 26, and a
// symmetric relation (joining two objects) needs each pair once.
constexpr std::array<std::array<int, 3>, 13> kHalfNeighbours = {{{1, -1, -1}, {1, -1, 0}, {1, -1, 1},
                                                                 {1, 0, -1},  {1, 0, 0},  {1, 0, 1},
                                                                 {1, 1, -1},  {1, 1, 0},  {1, 1, 1},
                                                                 {0, 1, -1},  {0, 1, 0},  {0, 1, 1},
                                                                 {0, 0, 1}}};

class LatticeVote {
 public:
  LatticeVote(const LabelledCloud& cloud, const ScanImage& image, const std::vector<std::uint8_t>& candidate,
              const ObjectConfig& config)
      : cloud_(cloud), candidate_(candidate), config_(config), image_(image),
        candidateHere_(cloud.points.size(), 0), slender_(cloud.points.size(), 0),
        wideDirections_(cloud.points.size(), 0) {
    candidates_.reserve(cloud.points.size());
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      candidateHere_[i] = candidate[i] && image_.ownerOf(i) == static_cast<int>(i);
      if (candidateHere_[i]) candidates_.push_back(static_cast<int>(i));
    }
    // The walks look at every pixel of every line in four directions; a byte per pixel finds a
    // line's candidates without following point indices (walkLines). An organized cloud's pixel
    // is its point: the candidate flags are that image already.
    if (!image_.organized) {
      candidatePixel_.resize(image_.point.size());
      for (std::size_t p = 0; p < image_.point.size(); ++p) candidatePixel_[p] = isCandidate(image_.point[p]);
    }
  }

  std::vector<std::uint8_t> run() {
    // Flatness and objects are the object test's only (slenderShare needs neither).
    flat_.assign(cloud_.points.size(), 0);
    parent_.resize(cloud_.points.size());
    for (const int i : candidates_) parent_[static_cast<std::size_t>(i)] = i;
    links_.reserve(4 * candidates_.size());  // at most one link per candidate and direction
    for (const Direction& d : kDirections) walkLines(d, true);
    // Objects are joined only now, when every point's shape is known: a surface (below) joins
    // nothing, so a deck, an abutment or a wall touching the members is its own object and the
    // lattice keeps its own vote.
    findSurfaces();
    markFringe();
    for (const auto& [a, b] : links_)
      if (!isSurface(a) && !isSurface(b)) unite(a, b);
    joinObjects([this](int i) { return candidateHere_[static_cast<std::size_t>(i)] && !isSurface(i); });
    splitFailedObjects();
    return keepLatticeObjects();
  }

  // Rows and columns only: enough to tell ground (wide both ways) from members (narrow one way),
  // at half the cost.
  double slenderShare() {
    walkLines(kDirections[0], false);
    walkLines(kDirections[1], false);
    // Only seen points vote, as in the object test: slender, or wide both ways. A member next to
    // the sensor cut by the field of view or by an occluder is neither, and is no evidence that
    // the band is ground. In a projected dense cloud an empty pixel says nothing, so a thinned
    // ground (the authors' 25k cut) is mostly neither too: there every point votes.
    std::size_t seen = 0, slender = 0;
    for (const int i : candidates_) {
      const bool isSlender = slender_[static_cast<std::size_t>(i)] != 0;
      seen += isSlender || wideDirections_[static_cast<std::size_t>(i)] >= 2 || !image_.emptyIsSky;
      slender += isSlender;
    }
    return seen > 0 ? static_cast<double>(slender) / static_cast<double>(seen) : 0.0;
  }

 private:
  // A candidate that holds its own pixel (in a projected dense cloud the nearer of two does).
  bool isCandidate(int i) const { return i >= 0 && candidateHere_[static_cast<std::size_t>(i)]; }
  const Eigen::Vector3f& at(int i) const { return points_[static_cast<std::size_t>(i)]; }
  float range(int i) const { return ranges_[static_cast<std::size_t>(i)]; }
  // How far apart two neighbouring pixels along the current direction may be on one surface.
  float limit(int i) const { return std::max(minLink_, linkScale_ * range(i)); }
  // The point in row r, column c; c may be up to one image width outside [0, width): it wraps.
  int pixel(int r, int c) const {
    if (c < 0) c += width_;
    else if (c >= width_) c -= width_;
    return pixels_[static_cast<std::size_t>(r * width_ + c)];
  }

  // b follows a (`pixels` steps on) on one surface: close in 3D, or in line with the point before
  // a or the one after b - a surface seen at a grazing angle (up to ~87 deg from the ray, steps of
  // up to 20 pixel footprints) has big but steady steps.
  bool linked(int before, int a, int b, int after, int pixels) const {
    const float l = limit(a), l2 = l * l, steps = static_cast<float>(pixels * pixels);
    const float gap2 = (at(a) - at(b)).squaredNorm();
    if (gap2 <= l2 * steps) return true;
    const float grazing = grazingScale_ * range(a);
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

  // Splits one line of entries into runs of linked candidates, records the links between their
  // points, and marks the points of each run that is bounded at both ends and at most a member
  // wide as slender. A single empty pixel between two linked candidates (a dropout) is bridged,
  // and with bridge_gaps so are an occluder and a crack (bridgesGap), in the object test and the
  // plane check alike. line_ holds the line between two sentinels: what lies before
  // its first and after its last entry (the image border, or for a cyclic row its wrap-around).
  void walk() {
    const int* line = line_.data() + 1;  // line[-1] and line[n] are the sentinels
    const int n = static_cast<int>(line_.size()) - 2;
    run_.clear();
    pieces_.clear();
    piecePoints_.clear();
    int before = kBorder;  // the entry before the open run
    int firstK = 0, lastK = 0;  // the line positions of the open run's first and last point
    const auto close = [&](int beyond) {
      if (run_.empty()) return;
      pieces_.push_back({piecePoints_.size(), run_.size(), firstK, lastK, before, beyond});
      piecePoints_.insert(piecePoints_.end(), run_.begin(), run_.end());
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
            if (joining_) links_.push_back({last, e});
            run_.push_back(e);
            lastK = k;
            continue;
          }
          close(adjacent ? e : kEmpty);
        }
        before = line[k - 1];
        run_.push_back(e);
        firstK = lastK = k;
        continue;
      }
      if (run_.empty()) continue;
      const bool dropout = e == kEmpty && line[k - 1] == run_.back() && isCandidate(line[k + 1]);
      if (!dropout) close(e);
    }
    close(line[n]);
    // Pieces of one surface on either side of something in front of it, or of a crack seen
    // through it, are one run (bridgesGap): the occluder or the crack does not end the surface.
    pieceAt_.assign(static_cast<std::size_t>(n), -1);
    for (std::size_t p = 0; p < pieces_.size(); ++p) pieceAt_[static_cast<std::size_t>(pieces_[p].firstK)] = static_cast<int>(p);
    taken_.assign(pieces_.size(), 0);
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      if (taken_[p]) continue;
      std::size_t tail = p;
      run_.clear();
      appendPiece(p);
      // (No link is added across the gap: what lies behind an occluder joins its object in 3D
      // or not at all; a link there joined a deck's patch to a crown's and bent it below the
      // surface's flat share.)
      for (int next; config_.bridgeGaps && (next = bridgesGap(line, tail)) >= 0;) {
        const auto q = static_cast<std::size_t>(next);
        appendPiece(q);
        taken_[q] = 1;
        tail = q;
      }
      classifyRun(pieces_[p].before, pieces_[tail].beyond);
    }
  }

  void appendPiece(std::size_t p) {
    const auto from = piecePoints_.begin() + static_cast<std::ptrdiff_t>(pieces_[p].from);
    run_.insert(run_.end(), from, from + static_cast<std::ptrdiff_t>(pieces_[p].size));
  }

  // The piece of the same line that continues piece p's surface across a gap, or -1.
  // - An occluder: a deck seen through the guard rails in front of it, a wall behind posts. The
  //   lines crossing the occluder break into pieces that neither show the surface's width (each
  //   ends at an occluder: not bounded) nor let it be wide, and the deck's strips rode on the
  //   lattice's vote. Everything between the pieces (at least one entry) is a return nearer than
  //   p's last point by more than the link distance.
  // - A crack: one pixel between the pieces sees past them (a return farther by more than the
  //   link distance). The 5 mm gap between two scaffold boards, seen across, shows the ground
  //   through one pixel, and each board was a bounded 0.22 m run: a flat bar, slender.
  // Either way the two pieces must lie on one line to within the link distance: the next
  // piece's first point on the line through p's ends, and p's last point on the line through
  // the next piece's ends, each where that piece is longer than the link distance. Where
  // neither is, behind an occluder the pieces must be within the link distance per pixel (as
  // `linked`); across a crack they are not bridged (a beam and a pipe a crack apart at 12 m, 0.36 m
  // apart in depth, were one wide run). A member's run across it ends at the background, not
  // behind an occluder, and a member in front of a wall is off the wall's line.
  int bridgesGap(const int* line, std::size_t p) const {
    const Piece& a = pieces_[p];
    const int last = piecePoints_[a.from + a.size - 1];
    const float l = limit(last), nearer = range(last) - l;
    const int n = static_cast<int>(pieceAt_.size());
    int k = a.lastK + 1;
    bool crack = false;
    if (k + 1 < n && line[k] >= 0 && range(line[k]) > range(last) + l && pieceAt_[static_cast<std::size_t>(k + 1)] >= 0) {
      ++k;  // a crack
      crack = true;
    } else {
      for (;; ++k) {
        if (k >= n) return -1;
        const int e = line[k];
        if (e < 0) return -1;  // sky or the image border: nothing in front
        if (range(e) >= nearer) break;  // e holds a pixel: a return
      }
      if (k == a.lastK + 1) return -1;
    }
    const int next = pieceAt_[static_cast<std::size_t>(k)];
    if (next < 0 || taken_[static_cast<std::size_t>(next)]) return -1;
    const Piece& b = pieces_[static_cast<std::size_t>(next)];
    const int first = piecePoints_[b.from];
    // +1: q continues the line from p0 through p1, 0: it does not, -1: p0-p1 too short to tell.
    const auto continues = [&](int p0, int p1, int q) {
      const Eigen::Vector3f d = at(p1) - at(p0);
      const float length = d.norm();
      if (length < l) return -1;
      const Eigen::Vector3f u = d / length, e = at(q) - at(p1);
      const float along = e.dot(u);
      return along > 0 && (e - along * u).squaredNorm() <= l * l ? 1 : 0;
    };
    const int fromA = continues(piecePoints_[a.from], last, first);
    const int fromB = continues(piecePoints_[b.from + b.size - 1], first, last);
    if (fromA == 0 || fromB == 0) return -1;
    if (fromA < 0 && fromB < 0) {
      if (crack) return -1;
      const float pixels = static_cast<float>(k - a.lastK);
      if ((at(first) - at(last)).squaredNorm() > l * l * pixels * pixels) return -1;
    }
    return next;
  }

  // Decides the run in run_ (the entries before its first and after its last point: before,
  // beyond): member-wide and bounded at both ends is slender, wider than a member is wide.
  void classifyRun(int before, int beyond) {
    if (run_.size() == 1) {  // a lone pixel (width = one footprint <= widest): member-wide, no width shown
      narrow_[static_cast<std::size_t>(run_[0])] = 1;
      run_.clear();
      return;
    }
    const int first = run_.front(), last = run_.back();
    const float r = 0.5f * (range(first) + range(last));
    const float width = (at(first) - at(last)).norm() + footprint_ * r;
    const float widest = std::max(static_cast<float>(config_.maxMemberWidth), 2.0f * footprint_ * r);
    // A member's face seen square-on is as wide as its section, and the estimate is off by up to
    // a footprint either way by the phase of the pixels on it (a post has one phase for all its
    // rows: all slender or all wide). A flat run bounded at both ends and within a footprint of the
    // widest section is such a face, as each face of a corner is (showsCorner); a trunk's arc or a
    // crown's lump is not flat. Cut by an occluder or the view it shows no width and stays wide.
    // Like a corner, a face is a member's only if the lines beside it cross the same prism as
    // narrow: a line cutting a slab's or a board's corner is a short flat chord too.
    const bool face = width > widest && width <= static_cast<float>(config_.maxMemberWidth) + footprint_ * r &&
                      straightFace(0, run_.size() - 1) && bounded(first, before) && bounded(last, beyond);
    const bool corner = width > widest && !face && showsCorner(width, r);
    const std::uint8_t narrow = width <= widest || face || corner;
    std::uint8_t* const narrowOut = narrow_.data();  // a local: the byte stores cannot move it
    for (int i : run_) narrowOut[static_cast<std::size_t>(i)] = narrow;
    if (corner || face) {  // decided once the lines beside it are known (settleCorners)
      cornerRuns_.push_back({cornerPoints_.size(), run_.size(), bounded(first, before) && bounded(last, beyond)});
      cornerPoints_.insert(cornerPoints_.end(), run_.begin(), run_.end());
      run_.clear();
      return;
    }
    if (width > widest) {  // wide whatever lies beyond its ends
      std::uint8_t* const wide = wideDirections_.data();
      for (int i : run_) ++wide[static_cast<std::size_t>(i)];
      if (columns_ && joining_) markFlat();  // flatness only tells surfaces (run), not slenderShare
    } else if (bounded(first, before) && bounded(last, beyond)) {  // (a lone pixel left above)
      std::uint8_t* const slender = slender_.data();
      for (int i : run_) slender[static_cast<std::size_t>(i)] = 1;
    }
    run_.clear();
  }

  // A box member seen across its corner is up to sqrt(2) x its section wide (a 0.4 m section:
  // 0.57 m), wider than max_member_width, which holds a round section of any view. Such a run is
  // still a member's when it shows that corner: two flat faces meeting at the point farthest from
  // its chord, each at most max_member_width (plus a pixel) and each straight to the range noise
  // (RMS within kFlatTolerance). A round trunk bends all across (a 0.5 m trunk's quarter arc: 7 cm
  // off its chord), a crown is lumpy, and with fewer than three points a face shows neither.
  bool showsCorner(float width, float r) const {
    const std::size_t n = run_.size();
    const float pixel = footprint_ * r, face = static_cast<float>(config_.maxMemberWidth) + pixel;
    if (n < 2 * kFacePoints - 1 || width > std::sqrt(2.0f) * static_cast<float>(config_.maxMemberWidth) + pixel)
      return false;
    const Eigen::Vector3f a = at(run_.front()), b = at(run_.back());
    const Eigen::Vector3f axis = (b - a).normalized();
    std::size_t corner = 0;
    float farthest = -1;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const Eigen::Vector3f d = at(run_[k]) - a;
      const float off = (d - d.dot(axis) * axis).squaredNorm();
      if (off > farthest) {
        farthest = off;
        corner = k;
      }
    }
    if (corner + 1 < kFacePoints || corner + kFacePoints > n) return false;
    const auto flatFace = [&](std::size_t from, std::size_t to) {
      return (at(run_[to]) - at(run_[from])).norm() <= face && straightFace(from, to);
    };
    // ...and the faces turn at the corner, by at least kCornerTurn: a box's corner is 90 deg
    // (seen along any line across the member, well off straight), a strip of one flat face 0.
    const Eigen::Vector3f c = at(run_[corner]);
    if ((a - c).normalized().dot((b - c).normalized()) < -std::cos(kCornerTurn)) return false;
    return flatFace(0, corner) && flatFace(corner, n - 1);
  }

  // Points run_[from .. to] of the open run are one flat face: at least kFacePoints of them, within
  // kFlatTolerance (RMS) of the chord between the first and the last.
  bool straightFace(std::size_t from, std::size_t to) const {
    if (to < from + kFacePoints - 1) return false;
    const Eigen::Vector3f p = at(run_[from]), q = at(run_[to]);
    const Eigen::Vector3f u = (q - p).normalized();
    float sum = 0;
    for (std::size_t k = from + 1; k < to; ++k) {
      const Eigen::Vector3f d = at(run_[k]) - p;
      sum += (d - d.dot(u) * u).squaredNorm();
    }
    return sum <= kFlatTolerance * kFlatTolerance * static_cast<float>(to - from - 1);
  }

  // A member is a prism: the lines on both sides of a run across it cross it as narrow. A run that
  // shows a corner (or one member-wide flat face, classifyRun) only where a line cuts a big box's
  // vertex (the line beside it, further in, crosses whole faces) is not a member's: it is wide. A corner run stays member-wide when some
  // point of it has, on each side, a neighbouring line's point on the same surface (within the
  // link distance) whose run is member-wide too.
  void settleCorners() {
    const int w = image_.width, h = image_.height;
    const float across = static_cast<float>(std::max(image_.rowStep, image_.colStep));
    const auto beside = [&](int i, int side) {
      const int p = image_.pixelOf.empty() ? i : image_.pixelOf[static_cast<std::size_t>(i)];
      int r = p / w, c = p % w;
      if (rowsWalk_) r += side;
      else c = (c + side + w) % w;
      if (r < 0 || r >= h) return false;
      const int j = image_.point[static_cast<std::size_t>(r * w + c)];
      if (!isCandidate(j) || !narrow_[static_cast<std::size_t>(j)]) return false;
      const float l = std::max(static_cast<float>(config_.minLink), static_cast<float>(config_.linkPixels) * across * range(i));
      return (at(i) - at(j)).squaredNorm() <= l * l;
    };
    for (const CornerRun& run : cornerRuns_) {
      const int* points = cornerPoints_.data() + run.from;
      bool before = false, after = false;
      for (std::size_t k = 0; k < run.size && !(before && after); ++k) {
        before = before || beside(points[k], -1);
        after = after || beside(points[k], 1);
      }
      if (before && after) {
        if (run.bounded)
          for (std::size_t k = 0; k < run.size; ++k) slender_[static_cast<std::size_t>(points[k])] = 1;
        continue;
      }
      for (std::size_t k = 0; k < run.size; ++k) ++wideDirections_[static_cast<std::size_t>(points[k])];
      if (columns_ && joining_) {
        run_.assign(points, points + run.size);
        markFlat();
        run_.clear();
      }
    }
    cornerRuns_.clear();
    cornerPoints_.clear();
  }

  // Walks every line of the image along d; with `join`, linked neighbours join one object.
  void walkLines(const Direction& d, bool join) {
    footprint_ = static_cast<float>(std::hypot(d.dr * image_.rowStep, d.dc * image_.colStep));
    linkScale_ = static_cast<float>(config_.linkPixels) * footprint_;  // (the products limit() took)
    grazingScale_ = kGrazingFootprints * footprint_;
    joining_ = join;
    columns_ = d.dr == 1 && d.dc == 0;
    rowsWalk_ = d.dr == 0;
    narrow_.assign(cloud_.points.size(), 0);
    const int w = image_.width, h = image_.height;
    // Each line is handed to walk() only from its first to its last candidate, between the
    // entries beyond them as sentinels: before the first and after the last candidate walk()
    // only skips entries, so the runs are the same as over the whole line.
    const std::uint8_t* candidate = image_.organized ? candidateHere_.data() : candidatePixel_.data();
    if (d.dr == 0) {  // rows wrap around 360 deg: each starts at a pixel that is no candidate
      for (int r = 0; r < h; ++r) {
        const std::uint8_t* row = candidate + static_cast<std::ptrdiff_t>(r) * w;
        int start = 0;
        while (start < w && row[start]) ++start;
        if (start == w) start = 0;  // a full ring of candidates: cut anywhere
        const auto held = [&](int k) { return row[k < w ? k : k - w]; };  // k in [0, 2w)
        int first = 0, last = w - 1;
        while (first < w && !held(start + first)) ++first;
        if (first == w) continue;  // no candidate in this row
        while (!held(start + last)) --last;
        line_.resize(static_cast<std::size_t>(last - first + 3));
        for (int k = first - 1; k <= last + 1; ++k) line_[static_cast<std::size_t>(k - first + 1)] = pixel(r, start + k);
        walk();
      }
      settleCorners();
      return;
    }
    // Columns and diagonals, from the top row down; line c holds column c + r * dc (wrapping
    // around 360 deg) in row r. The first and last row of a candidate on each line, from one
    // pass over the image in memory order (skipping 8 pixels without a candidate at a time).
    const auto wrap = [w](int c) { return c < 0 ? c + w : c >= w ? c - w : c; };
    lineFirst_.assign(static_cast<std::size_t>(w), h);
    lineLast_.assign(static_cast<std::size_t>(w), -1);
    for (int r = 0, shift = 0; r < h; ++r, shift = wrap(shift + d.dc)) {  // shift = r * dc mod w
      const std::uint8_t* row = candidate + static_cast<std::ptrdiff_t>(r) * w;
      for (int c = 0; c < w; ++c) {
        if ((c & 7) == 0 && c + 8 <= w) {
          std::uint64_t eight;
          std::memcpy(&eight, row + c, sizeof eight);
          if (eight == 0) {
            c += 7;
            continue;
          }
        }
        if (!row[c]) continue;
        const auto line = static_cast<std::size_t>(wrap(c - shift));
        if (lineFirst_[line] == h) lineFirst_[line] = r;  // rows ascend
        lineLast_[line] = r;
      }
    }
    for (int c = 0; c < w; ++c) {
      const int first = lineFirst_[static_cast<std::size_t>(c)], last = lineLast_[static_cast<std::size_t>(c)];
      if (last < 0) continue;  // no candidate on this line
      const int shift = static_cast<int>((static_cast<long>(first) * d.dc % w + w) % w);
      int column = wrap(c + shift);  // the line's column in row `first`
      line_.resize(static_cast<std::size_t>(last - first + 3));
      int* out = line_.data();
      *out++ = first == 0 ? kBorder : pixel(first - 1, wrap(column - d.dc));
      for (int r = first; r <= last; ++r, column = wrap(column + d.dc)) *out++ = pixel(r, column);
      *out = last == h - 1 ? kBorder : pixel(last + 1, column);
      walk();
    }
    settleCorners();
  }

  // A scan column is a vertical plane through the sensor; where it crosses a planar surface its
  // points lie on a straight line (to the range noise), where it crosses a crown lump or a
  // boulder they bend. A point of the open run is flat when the run is straight over kFlatReach
  // on either side of it (the middle point within kFlatTolerance of the chord): a 1.5 m crown
  // bends 2 cm off a 0.5 m chord both ways, a plane only by its noise, and a point beside a
  // block's edge is straight on the side of its own face.
  void markFlat() {
    const std::size_t n = run_.size();
    arc_.assign(n, 0.0f);
    for (std::size_t k = 1; k < n; ++k) arc_[k] = arc_[k - 1] + (at(run_[k]) - at(run_[k - 1])).norm();
    const auto straight = [&](std::size_t from, std::size_t to) {
      if (arc_[to] - arc_[from] < 0.5f * kFlatReach) return false;  // too short to show a bend
      const float middle = 0.5f * (arc_[from] + arc_[to]);
      const auto m = static_cast<std::size_t>(std::lower_bound(arc_.begin() + static_cast<std::ptrdiff_t>(from),
                                                               arc_.begin() + static_cast<std::ptrdiff_t>(to), middle) -
                                              arc_.begin());
      const Eigen::Vector3f a = at(run_[from]), axis = (at(run_[to]) - a).normalized(), d = at(run_[m]) - a;
      return (d - d.dot(axis) * axis).squaredNorm() <= kFlatTolerance * kFlatTolerance;
    };
    std::size_t back = 0, ahead = 0;
    for (std::size_t k = 0; k < n; ++k) {
      while (back + 1 < k && arc_[k] - arc_[back + 1] >= kFlatReach) ++back;
      if (ahead < k) ahead = k;
      while (ahead + 1 < n && arc_[ahead] - arc_[k] < kFlatReach) ++ahead;
      if (straight(back, k) || straight(k, ahead)) flat_[static_cast<std::size_t>(run_[k])] = 1;
    }
  }

  bool isWide(int i) const { return wideDirections_[static_cast<std::size_t>(i)] == 4; }
  // The surface a wide point's pixel covers. Facing the sensor that is range^2 x the pixel's solid
  // angle; at a grazing angle it is up to 1 / cos(incidence) times more: a wall beside the sensor
  // or the deck it stands on, seen nearly edge-on, covers square metres in a few thousand pixels.
  // Measured as the parallelogram spanned by the steps to the next pixel along the row and along
  // the column (where those are wide candidates too, within the grazing steps `linked` accepts),
  // never less than the facing area and at most kGrazingFootprints times it.
  double pixelArea(int i) const {
    const double facing = image_.rowStep * image_.colStep * static_cast<double>(range(i)) * range(i);
    const int here = image_.pixelOf.empty() ? i : image_.pixelOf[static_cast<std::size_t>(i)];
    const int r = here / image_.width, c = here % image_.width;
    const auto step = [&](int dr, int dc, double spacing, Eigen::Vector3f& out) {
      for (const int sign : {1, -1}) {
        const int rr = r + sign * dr;
        if (rr < 0 || rr >= image_.height) continue;
        const int j = pixel(rr, c + sign * dc);
        if (!isCandidate(j) || !isWide(j)) continue;
        const Eigen::Vector3f d = at(j) - at(i);
        if (d.norm() > kGrazingFootprints * spacing * range(i)) continue;
        out = d;
        return true;
      }
      return false;
    };
    Eigen::Vector3f along, down;
    if (!step(0, 1, image_.colStep, along) || !step(1, 0, image_.rowStep, down)) return facing;
    const double spanned = along.cross(down).norm();
    return std::clamp(spanned, facing, static_cast<double>(kGrazingFootprints) * facing);
  }
  // A surface: a connected patch of points wider than a member in every direction, mostly flat
  // and more than kSurfaceArea of it - a deck, a wall, an abutment, a panel (a smaller flat patch
  // spreading both ways beyond a member's section, over jointArea, is a flat board). A lattice's joints
  // and gussets are wide and flat too, but small; a crown or a boulder is wide but not flat. No
  // member is a surface, and no lattice is mostly one, so a surface is never structure.
  void findSurfaces() {
    const std::size_t n = cloud_.points.size();
    std::vector<int> parent(n);
    for (const int i : candidates_) parent[static_cast<std::size_t>(i)] = i;  // only wide candidates join
    const auto rootOf = [&](int a) {
      while (parent[static_cast<std::size_t>(a)] != a)
        a = parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
      return a;
    };
    const auto join = [&](int a, int b) {
      const int ra = rootOf(a), rb = rootOf(b);
      if (ra != rb) parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    };
    for (const auto& [a, b] : links_)
      if (isWide(a) && isWide(b)) join(a, b);
    // A deck or a wall seen through the members in front of it is cut into pieces: pieces within
    // join_distance in 3D are one surface (a lattice's joints lie a panel apart).
    joinInSpace([this](int i) { return isCandidate(i) && isWide(i); }, join);
    // Size: the flat points' own area (pixelArea), so a wall or deck seen edge-on from beside it
    // counts its square metres. Flat share: on the facing areas (range^2 x solid angle), as the
    // sensor sees the patch, so a rough patch's grazing pixels do not weigh more in it.
    // Summed per patch at a compact id of its root (not per point: 24 bytes a pixel to clear).
    // Candidates ascend and a root is its patch's smallest index, so it is seen first.
    const double pixel = image_.rowStep * image_.colStep;
    std::vector<int> patchOf(n);
    std::size_t patches = 0;
    for (const int point : candidates_)
      if (isWide(point) && rootOf(point) == point) patchOf[static_cast<std::size_t>(point)] = static_cast<int>(patches++);
    std::vector<double> flatArea(patches, 0.0), area(patches, 0.0), flatFacing(patches, 0.0);
    for (const int point : candidates_) {
      const auto i = static_cast<std::size_t>(point);
      if (!isWide(point)) continue;
      const auto r = static_cast<std::size_t>(patchOf[static_cast<std::size_t>(rootOf(point))]);
      const double facing = pixel * image_.range[i] * image_.range[i];
      area[r] += facing;
      if (!flat_[i]) continue;
      flatFacing[r] += facing;
      flatArea[r] += pixelArea(static_cast<int>(i));
    }
    const double section = std::sqrt(2.0) * config_.maxMemberWidth, joint = jointArea(config_);
    std::vector<std::uint8_t> isSurfacePatch(patches, 0);
    flatBoard_.assign(patches, 0);  // first: flat and of a board's area; then: spread both ways too
    for (std::size_t r = 0; r < patches; ++r) {
      if (flatFacing[r] < kSurfaceFlatShare * area[r]) continue;
      isSurfacePatch[r] = flatArea[r] > kSurfaceArea;
      flatBoard_[r] = !isSurfacePatch[r] && flatArea[r] > joint;
    }
    // The spread of those patches' wide points (a board's two ways, a member's face one).
    std::vector<PointMoments> moments(patches);
    for (const int point : candidates_) {
      if (!isWide(point)) continue;
      const auto r = static_cast<std::size_t>(patchOf[static_cast<std::size_t>(rootOf(point))]);
      if (flatBoard_[r]) moments[r].add(at(point));
    }
    for (std::size_t r = 0; r < patches; ++r) flatBoard_[r] = flatBoard_[r] && moments[r].spread() > section;
    surface_.assign(n, 0);
    patch_.assign(n, -1);
    for (const int point : candidates_) {
      const auto i = static_cast<std::size_t>(point);
      if (!isWide(point)) continue;
      const auto r = static_cast<std::size_t>(patchOf[static_cast<std::size_t>(rootOf(point))]);
      surface_[i] = isSurfacePatch[r];
      patch_[i] = static_cast<int>(r);
    }
    patchCount_ = patches;
  }
  bool isSurface(int i) const { return surface_[static_cast<std::size_t>(i)] != 0; }

  // The rest of a surface's patch - its bent rim, the ring around a blind spot in the ground - is
  // cut off with it, and on its own could look slender. Points within about kFringe of a surface
  // (in the same or a neighbouring kFringe cell) are its fringe: they vote wide.
  void markFringe() {
    const std::size_t n = cloud_.points.size();
    std::size_t count = 0;
    for (const int i : candidates_) count += surface_[static_cast<std::size_t>(i)];
    fringe_.assign(n, 0);
    if (count == 0) return;
    // The surface's cells, then those cells grown by one cell each way: a point is fringe when
    // its own cell is in the grown set (one lookup per point instead of 27).
    CellTable surfaceCells(count);
    std::vector<Cell> cells;
    for (const int point : candidates_) {
      const auto i = static_cast<std::size_t>(point);
      if (!surface_[i]) continue;
      const Cell c = cellOf(cloud_.points[i], kFringe);
      const std::uint64_t k = cellKey(c);
      const std::size_t s = surfaceCells.slotOf(k);
      if (surfaceCells.holds(s)) continue;
      surfaceCells.put(s, k, 0);
      cells.push_back(c);
    }
    CellTable near(27 * cells.size());
    for (const Cell& c : cells)
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const std::uint64_t k = cellKey(c[0] + dx, c[1] + dy, c[2] + dz);
            near.put(near.slotOf(k), k, 0);
          }
    for (const int point : candidates_) {
      const auto i = static_cast<std::size_t>(point);
      if (surface_[i]) continue;
      fringe_[i] = near.holds(near.slotOf(cellKey(cellOf(cloud_.points[i], kFringe))));
    }
  }


  // Whether a point is seen wide (its runs, or a surface's fringe) or seen slender, as voted.
  bool votesWide(std::size_t i) const { return wideDirections_[i] == 4 || (fringe_[i] && !slender_[i]); }
  bool votesSlender(std::size_t i) const { return slender_[i] && !votesWide(i); }

  // A lattice touching a tree is one object with the crown (a member through the foliage, a
  // crown within join_distance of a leg), and a crown close to the sensor has more points than
  // the whole lattice: the crown outvoted it and the lattice was lost (transmission_trees: 36 of
  // 50 clouds). An object that fails its vote is therefore split where its points' own
  // neighbourhoods disagree: each point takes the verdict of the seen points in its join_distance
  // cell and the 26 around it (slender or wide by the same share as the vote), and the object's
  // links and joins are kept only between points of one verdict; each part then votes on its
  // own. A neighbourhood with fewer than kNeighbourhoodEvidence seen points keeps the object's
  // verdict. An object that passes is not split: its joints are wide neighbourhoods, and stay.
  void splitFailedObjects() {
    const std::size_t n = cloud_.points.size();
    std::vector<int> seen(n, 0), slender(n, 0);
    objectOf_.assign(n, -1);
    for (const int point : candidates_) {
      const auto i = static_cast<std::size_t>(point);
      if (isSurface(point)) continue;
      const auto r = static_cast<std::size_t>(root(point));
      objectOf_[i] = static_cast<int>(r);
      seen[r] += votesSlender(i) || votesWide(i);
      slender[r] += votesSlender(i);
    }
    objectPasses_.assign(n, 0);  // read only at objects' roots, which are candidates
    bool anyFailed = false;
    for (const int object : candidates_) {
      const auto r = static_cast<std::size_t>(object);
      objectPasses_[r] = slender[r] >= config_.minSlenderFraction * seen[r];
      anyFailed = anyFailed || (seen[r] > 0 && !objectPasses_[r]);
    }
    if (!anyFailed) return;
    // Seen slender and wide points per cell (the join cells: cells holding only surface points
    // count none), then each cell's verdict over its 27.
    joinCells();
    const std::size_t cellCount = cellNeighbours_.size();
    std::vector<int> slenderIn(cellCount, 0), wideIn(cellCount, 0);
    for (const int point : candidates_) {
      const auto i = static_cast<std::size_t>(point);
      if (objectOf_[i] < 0) continue;
      const auto id = static_cast<std::size_t>(joinCellOf_[i]);
      slenderIn[id] += votesSlender(i);
      wideIn[id] += votesWide(i);
    }
    constexpr std::uint8_t kUndecided = 2;
    std::vector<std::uint8_t> cellVerdict(cellCount, kUndecided);
    for (std::size_t id = 0; id < cellCount; ++id) {
      int sl = slenderIn[id], wi = wideIn[id];
      for (const int other : cellNeighbours_[id]) {
        if (other < 0) continue;
        sl += slenderIn[static_cast<std::size_t>(other)];
        wi += wideIn[static_cast<std::size_t>(other)];
      }
      if (sl + wi >= kNeighbourhoodEvidence) cellVerdict[id] = sl >= config_.minSlenderFraction * (sl + wi);
    }
    // side: 2 for every point of a passing object (it stays whole), else the point's verdict.
    std::vector<std::uint8_t> side(n, 2);
    for (const int point : candidates_) {
      const auto i = static_cast<std::size_t>(point);
      if (objectOf_[i] < 0 || objectPasses_[static_cast<std::size_t>(objectOf_[i])]) continue;
      const std::uint8_t v = cellVerdict[static_cast<std::size_t>(joinCellOf_[i])];
      side[i] = v == kUndecided ? 0 : v;  // the object's own verdict: it failed
    }
    for (const int i : candidates_) parent_[static_cast<std::size_t>(i)] = i;  // only candidates are ever joined
    for (const auto& [a, b] : links_)
      if (!isSurface(a) && !isSurface(b) && side[static_cast<std::size_t>(a)] == side[static_cast<std::size_t>(b)])
        unite(a, b);
    for (const std::uint8_t which : {std::uint8_t{0}, std::uint8_t{1}})
      joinObjects([&](int i) { return objectOf_[static_cast<std::size_t>(i)] >= 0 && side[static_cast<std::size_t>(i)] == which; });
    // Passing objects are joined by the wider cell join: a piece of a member cut off by an
    // occluder (more than join_distance of it hidden) is taken in by the lattice beside it, which
    // has passed (point to point here cost pylon and transmission_tower recall).
    joinInSpace([&](int i) { return objectOf_[static_cast<std::size_t>(i)] >= 0 && side[static_cast<std::size_t>(i)] == 2; },
                [this](int a, int b) { unite(a, b); });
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

  // Pieces of a surface cut apart in the image by the members in front of it are joined when
  // they come near in 3D: one voxel grid of join_distance, each occupied cell joined to its
  // occupied neighbours, so pieces up to about 3 x join_distance apart join (a deck's pieces lie
  // a member's width apart). take(i): whether point i joins, only ever candidates: the cells are
  // the candidates' (joinCells), so each join looks up arrays, not a hash table; join(a, b):
  // unites two points' sets.
  template <typename Take, typename Join>
  void joinInSpace(Take take, Join join) {
    joinCells();
    cellHolder_.assign(cellNeighbours_.size(), -1);  // the first point taken in each cell
    occupied_.clear();
    for (const int i : candidates_) {
      if (!take(i)) continue;
      const int cell = joinCellOf_[static_cast<std::size_t>(i)];
      int& holder = cellHolder_[static_cast<std::size_t>(cell)];
      if (holder < 0) {
        holder = i;
        occupied_.push_back(cell);
      } else {
        join(holder, i);
      }
    }
    for (const int cell : occupied_) {
      const int here = cellHolder_[static_cast<std::size_t>(cell)];
      for (std::size_t m = 0; m < kHalfNeighbours.size(); ++m) {
        const int other = cellNeighbours_[static_cast<std::size_t>(cell)][m];
        if (other >= 0 && cellHolder_[static_cast<std::size_t>(other)] >= 0)
          join(here, cellHolder_[static_cast<std::size_t>(other)]);
      }
    }
  }

  // The cells of side `leaf` holding the candidates that take(i) accepts, in order of first use:
  // each such candidate's cell id in cellOfPoint (-1 for every other point), and the ids by key
  // in `table` (sized for the candidates).
  template <typename Take>
  std::vector<Cell> binCandidates(float leaf, Take take, CellTable& table, std::vector<int>& cellOfPoint) const {
    cellOfPoint.assign(cloud_.points.size(), -1);
    std::vector<Cell> cells;
    for (const int i : candidates_) {
      if (!take(i)) continue;
      const Cell c = cellOf(at(i), leaf);
      const std::uint64_t k = cellKey(c);
      const std::size_t s = table.slotOf(k);
      if (!table.holds(s)) {
        table.put(s, k, static_cast<int>(cells.size()));
        cells.push_back(c);
      }
      cellOfPoint[static_cast<std::size_t>(i)] = table.holder(s);
    }
    return cells;
  }

  // The join_distance cells of all candidates, hashed once per cloud: each candidate's cell and
  // each cell's 26 neighbours among them (the 13 of kHalfNeighbours first, then their opposites).
  void joinCells() {
    if (joinCellsBuilt_) return;
    joinCellsBuilt_ = true;
    const float leaf = static_cast<float>(config_.joinDistance);
    CellTable table(candidates_.size());
    const std::vector<Cell> cells = binCandidates(leaf, [](int) { return true; }, table, joinCellOf_);
    // Neighbourhood is symmetric: the cell at +d of `id` has `id` at -d, so 13 lookups fill 26.
    std::array<int, 26> none;
    none.fill(-1);
    cellNeighbours_.assign(cells.size(), none);
    const std::size_t half = kHalfNeighbours.size();
    for (std::size_t id = 0; id < cells.size(); ++id)
      for (std::size_t m = 0; m < half; ++m) {
        const auto& d = kHalfNeighbours[m];
        const std::size_t s = table.slotOf(cellKey(cells[id][0] + d[0], cells[id][1] + d[1], cells[id][2] + d[2]));
        if (!table.holds(s)) continue;
        const auto other = static_cast<std::size_t>(table.holder(s));
        cellNeighbours_[id][m] = table.holder(s);
        cellNeighbours_[other][half + m] = static_cast<int>(id);
      }
  }

  // An organized scan's pieces join point to point (joinWithin). A projected dense cloud's join
  // cell to cell (joinInSpace): its estimated grid and its pixels lost to collisions break the
  // runs' links that hold a member together in an organized scan, and left to a point join its
  // members' pieces were lost (the authors' 25k cut: recall 0.938 -> 0.927).
  template <typename Take>
  void joinObjects(Take take) {
    if (image_.emptyIsSky)
      joinWithin(take);
    else
      joinInSpace(take, [this](int a, int b) { unite(a, b); });
  }

  // Pieces of one object split in the image by something in front of them (a post cut in two by
  // a beam) are joined when two of their points come within join_distance in 3D - point to
  // point: whole cells of join_distance joined to their 26 neighbours reach up to 3.5 x as far,
  // and joined a trunk 0.6-1 m beside a tower's leg, or a lamp post beside a fence, to it.
  // The cells are reachCells' (side join_distance / sqrt(3)): any two points taken in one cell
  // are within join_distance and one set at once; a pair within join_distance lies in cells at
  // most two apart along each axis, and two such cells are compared only when their sets still
  // differ and the boxes of their points taken come that close. take(i): whether point i joins,
  // only ever candidates off every surface.
  template <typename Take>
  void joinWithin(Take take) {
    reachCells();
    const float reach = static_cast<float>(config_.joinDistance);
    const float reach2 = reach * reach;
    const std::size_t cellCount = reachCellCount_;
    // Each cell's points taken, contiguous (a counting sort), their box, and all of them one set.
    std::vector<int> start(cellCount + 1, 0);
    std::size_t count = 0;
    for (const int i : candidates_) {
      if (!take(i)) continue;
      ++start[static_cast<std::size_t>(reachCellOf_[static_cast<std::size_t>(i)]) + 1];
      ++count;
    }
    if (count == 0) return;
    for (std::size_t c = 0; c < cellCount; ++c) start[c + 1] += start[c];
    std::vector<int> order(count), fill(start.begin(), start.end() - 1);
    std::vector<Eigen::AlignedBox3f> box(cellCount);
    for (const int point : candidates_) {
      if (!take(point)) continue;
      const auto c = static_cast<std::size_t>(reachCellOf_[static_cast<std::size_t>(point)]);
      order[static_cast<std::size_t>(fill[c]++)] = point;
      box[c].extend(at(point));
      unite(order[static_cast<std::size_t>(start[c])], point);
    }
    // Whether some point of cell a is within reach of some point of cell b.
    const auto touch = [&](std::size_t a, std::size_t b) {
      for (int x = start[a]; x < start[a + 1]; ++x) {
        const Eigen::Vector3f& p = at(order[static_cast<std::size_t>(x)]);
        if (box[b].squaredExteriorDistance(p) > reach2) continue;
        for (int y = start[b]; y < start[b + 1]; ++y)
          if ((p - at(order[static_cast<std::size_t>(y)])).squaredNorm() <= reach2) return true;
      }
      return false;
    };
    for (const auto& [a, b] : reachPairs_) {
      const auto c = static_cast<std::size_t>(a), other = static_cast<std::size_t>(b);
      if (start[c] == start[c + 1] || start[other] == start[other + 1]) continue;
      const int here = order[static_cast<std::size_t>(start[c])], there = order[static_cast<std::size_t>(start[other])];
      if (root(here) == root(there)) continue;
      if (box[c].squaredExteriorDistance(box[other]) > reach2) continue;
      if (touch(c, other)) unite(here, there);
    }
  }

  // joinWithin's cells (side a hair under join_distance / sqrt(3), so that a cell's diagonal
  // stays within join_distance) of the candidates not on a surface, once per cloud, numbered in
  // (x, y, z) order, and the pairs of occupied cells at most two apart along each axis (each
  // pair once). In that order the cells at (x + dx, y + dy, z - 2 ... z + 2) are a run, and the
  // run's start only moves on as the cell does: one sweep per (dx, dy), no hashing.
  void reachCells() {
    if (reachBuilt_) return;
    reachBuilt_ = true;
    const float leaf = static_cast<float>(config_.joinDistance) / 1.7321f;
    CellTable table(candidates_.size());
    // A surface joins no object.
    const std::vector<Cell> found = binCandidates(leaf, [this](int i) { return !isSurface(i); }, table, reachCellOf_);
    // Keys whose order is (x, y, z) order: each index offset to be non-negative, 21 bits each.
    const auto ordered = [](std::int64_t x, std::int64_t y, std::int64_t z) {
      constexpr std::int64_t kOffset = 1 << 20;
      return (static_cast<std::uint64_t>(x + kOffset) << 42) | (static_cast<std::uint64_t>(y + kOffset) << 21) |
             static_cast<std::uint64_t>(z + kOffset);
    };
    std::vector<std::pair<std::uint64_t, int>> byKey(found.size());
    for (std::size_t c = 0; c < found.size(); ++c) byKey[c] = {ordered(found[c][0], found[c][1], found[c][2]), static_cast<int>(c)};
    std::sort(byKey.begin(), byKey.end());
    std::vector<int> rank(found.size());
    std::vector<std::uint64_t> keys(found.size());
    std::vector<Cell> cells(found.size());
    for (std::size_t r = 0; r < byKey.size(); ++r) {
      keys[r] = byKey[r].first;
      cells[r] = found[static_cast<std::size_t>(byKey[r].second)];
      rank[static_cast<std::size_t>(byKey[r].second)] = static_cast<int>(r);
    }
    for (const int i : candidates_) {
      int& cell = reachCellOf_[static_cast<std::size_t>(i)];
      if (cell >= 0) cell = rank[static_cast<std::size_t>(cell)];
    }
    reachCellCount_ = cells.size();
    reachPairs_.clear();
    const int count = static_cast<int>(cells.size());
    for (int dx = 0; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy) {
        if (dx == 0 && dy < 0) continue;  // the other half
        int from = 0;
        for (int c = 0; c < count; ++c) {
          const Cell& here = cells[static_cast<std::size_t>(c)];
          const std::uint64_t lowest = ordered(here[0] + dx, here[1] + dy, here[2] - 2);
          const std::uint64_t highest = ordered(here[0] + dx, here[1] + dy, here[2] + 2);
          if (dx == 0 && dy == 0) from = c + 1;  // the same column: the cells above this one
          else
            while (from < count && keys[static_cast<std::size_t>(from)] < lowest) ++from;
          for (int q = from; q < count && keys[static_cast<std::size_t>(q)] <= highest; ++q) reachPairs_.emplace_back(c, q);
        }
      }
  }

  // A wide patch riding on a lattice that passes (a crown grown into the members, a board or a
  // heap on them) is not split off by the vote, so it is told apart here by its shape. A heavy
  // member seen wide (a beam running away from the sensor, cut at a grazing angle every way; a
  // joint) is still a prism: within the join cell and the 26 around it (0.9 m) its patch's wide
  // points lie within a member's section of one line. A crown, a board or a heap spreads over
  // that neighbourhood both ways. Spread: the width of a uniform strip with the points' middle
  // principal variance, sqrt(12 x lambda1); a point is sheet-like when its neighbourhood's spread
  // exceeds a member's section (sqrt(2) x max_member_width, a box's diagonal, as in
  // rejectLoneMembers), decided on at least kNeighbourhoodEvidence points of its patch. A patch
  // at least kSheetShare of whose points are sheet-like is a sheet: not structure, whatever its
  // object's vote (the vote itself is unchanged).
  void markSheets() {
    const std::size_t n = cloud_.points.size();
    sheet_.assign(n, 0);
    const auto takes = [this](int i) { return isWide(i) && !isSurface(i); };
    std::size_t count = 0;
    for (const int i : candidates_) count += takes(i);
    if (count == 0) return;
    joinCells();
    // Moments of each patch's wide points per join cell, keyed by (cell, patch root).
    const auto keyOf = [](int cell, int patch) {
      return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell)) << 32) | static_cast<std::uint32_t>(patch);
    };
    CellTable table(count);
    std::vector<PointMoments> moments;
    std::vector<int> entryCell, entryPatch, entryOf(n, -1);
    for (const int i : candidates_) {
      if (!takes(i)) continue;
      const int cell = joinCellOf_[static_cast<std::size_t>(i)], patch = patch_[static_cast<std::size_t>(i)];
      const std::uint64_t k = keyOf(cell, patch);
      const std::size_t s = table.slotOf(k);
      if (!table.holds(s)) {
        table.put(s, k, static_cast<int>(moments.size()));
        moments.emplace_back();
        entryCell.push_back(cell);
        entryPatch.push_back(patch);
      }
      const int e = table.holder(s);
      entryOf[static_cast<std::size_t>(i)] = e;
      moments[static_cast<std::size_t>(e)].add(at(i));
    }
    const double section = std::sqrt(2.0) * config_.maxMemberWidth;
    std::vector<std::uint8_t> sheetLike(moments.size(), 0);
    for (std::size_t e = 0; e < moments.size(); ++e) {
      PointMoments total = moments[e];
      for (const int other : cellNeighbours_[static_cast<std::size_t>(entryCell[e])]) {
        if (other < 0) continue;
        const std::size_t s = table.slotOf(keyOf(other, entryPatch[e]));
        if (!table.holds(s)) continue;
        total.add(moments[static_cast<std::size_t>(table.holder(s))]);
      }
      if (total.n < kNeighbourhoodEvidence) continue;
      sheetLike[e] = total.spread() > section;
    }
    // Per patch: its wide points, and how many are sheet-like.
    std::vector<int> wide(patchCount_, 0), sheetLikeCount(patchCount_, 0);
    for (const int i : candidates_) {
      const int e = entryOf[static_cast<std::size_t>(i)];
      if (e < 0) continue;
      const auto r = static_cast<std::size_t>(patch_[static_cast<std::size_t>(i)]);
      ++wide[r];
      sheetLikeCount[r] += sheetLike[static_cast<std::size_t>(e)];
    }
    for (const int i : candidates_) {
      if (entryOf[static_cast<std::size_t>(i)] < 0) continue;
      const auto r = static_cast<std::size_t>(patch_[static_cast<std::size_t>(i)]);
      sheet_[static_cast<std::size_t>(i)] = sheetLikeCount[r] >= kSheetShare * wide[r];
    }
  }

  // An object stays when enough of it is slender, counting only points whose shape was seen:
  // slender (a member-wide run bounded at both ends in some direction) or wide (wider than a
  // member in every direction). A bar filling the view next to the sensor, cut by the edge of
  // the field of view, is neither, so it does not outvote the members seen around it.
  std::vector<std::uint8_t> keepLatticeObjects() {
    const std::size_t n = cloud_.points.size();
    std::vector<int> seen(n, 0), slender(n, 0), size(n, 0);
    // The object reaches the top or bottom of the view: its joints to the rest of its lattice may
    // be out of view. Touching a surface does not cut it (segmenter/README.md, rule 9): a surface
    // is never structure and joins no object, so nothing beyond it is the object's lattice, and
    // what touches one is mostly clutter - a trunk under its crown's flat facets, a post under a
    // canopy, a pole by a wall.
    std::vector<std::uint8_t> cut(n, 0);
    for (const int point : candidates_) {
      const auto i = static_cast<std::size_t>(point);
      if (isSurface(point)) continue;
      const auto r = static_cast<std::size_t>(root(point));
      seen[r] += votesSlender(i) || votesWide(i);
      slender[r] += votesSlender(i);
      ++size[r];
      const int row = image_.rowOf(static_cast<int>(i));
      cut[r] |= row == 0 || row == image_.height - 1;
    }
    std::vector<std::uint8_t> lattice(n, 0);
    for (const int object : candidates_) {  // roots are candidates
      const auto r = static_cast<std::size_t>(object);
      // An object whose shape was nowhere seen cannot be told from a lattice: kept.
      lattice[r] = size[r] > 0 && slender[r] >= config_.minSlenderFraction * seen[r];
    }
    // A part split off a failed object (a tree's trunk) is not excused from the lone-member test
    // by the view cutting it: what it is joined to is in view, and failed.
    for (const int i : candidates_)
      if (objectOf_[static_cast<std::size_t>(i)] >= 0 && !objectPasses_[static_cast<std::size_t>(objectOf_[static_cast<std::size_t>(i)])])
        cut[static_cast<std::size_t>(root(i))] = 0;
    if (config_.rejectLoneMembers) rejectLoneMembers(size, cut, lattice);
    markSheets();
    std::vector<std::uint8_t> keep(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!candidate_[i] || !isCandidate(image_.ownerOf(i))) continue;  // its pixel holds something else
      if (isSurface(image_.ownerOf(i)) || sheet_[static_cast<std::size_t>(image_.ownerOf(i))]) continue;
      const int patch = patch_[static_cast<std::size_t>(image_.ownerOf(i))];  // a flat board (findSurfaces)
      if (patch >= 0 && flatBoard_[static_cast<std::size_t>(patch)]) continue;
      keep[i] = lattice[static_cast<std::size_t>(root(image_.ownerOf(i)))];
    }
    return keep;
  }

  // A lattice is members joined at nodes in more than one direction. An object whose points all
  // lie within a member's width of one line is one straight member on its own - a lamp post, a
  // guy wire, a person, a pipe, a loose beam on the ground, a trunk under its crown - and not a
  // lattice. Unless the view cuts it: it may be joined to the rest of a lattice out of view.
  void rejectLoneMembers(const std::vector<int>& size, const std::vector<std::uint8_t>& cut,
                         std::vector<std::uint8_t>& lattice) {
    const std::size_t n = cloud_.points.size();
    // Each lattice root's members at members[start[r] ..), roots in ascending order (roots are
    // candidates).
    std::vector<int> start(n, 0);
    int total = 0;
    for (const int r : candidates_) {
      start[static_cast<std::size_t>(r)] = total;
      total += lattice[static_cast<std::size_t>(r)] ? size[static_cast<std::size_t>(r)] : 0;
    }
    std::vector<int> members(static_cast<std::size_t>(total));
    std::vector<int> fill(start);
    for (const int i : candidates_) {
      if (isSurface(i)) continue;
      const auto r = static_cast<std::size_t>(root(i));
      if (lattice[r]) members[static_cast<std::size_t>(fill[r]++)] = i;
    }
    for (const int object : candidates_) {
      const auto r = static_cast<std::size_t>(object);
      if (!lattice[r] || cut[r]) continue;
      const ClusterShape shape = clusterShape(cloud_.points, members.data() + start[r], static_cast<std::size_t>(size[r]));
      // extent[1]: across the object's main axis, in its widest other direction.
      // A member's points lie within its section's diagonal of its axis (a box's: sqrt(2) x its side).
      if (shape.extent[1] <= std::sqrt(2.0) * config_.maxMemberWidth) lattice[r] = 0;
    }
  }

  const LabelledCloud& cloud_;
  const std::vector<std::uint8_t>& candidate_;
  const ObjectConfig& config_;
  const ScanImage& image_;
  std::vector<std::uint8_t> candidateHere_;
  std::vector<std::uint8_t> slender_;         // per point: some run through it is slender
  std::vector<std::uint8_t> wideDirections_;  // per point: directions whose run is wider than a member
  std::vector<std::uint8_t> flat_;            // per point: its wide column run is straight
  std::vector<std::pair<int, int>> links_;    // neighbours on one surface, joined after the walks
  std::vector<std::uint8_t> surface_;         // per point: on a surface (findSurfaces)
  std::vector<std::uint8_t> fringe_;          // per point: near a surface (markFringe)
  std::vector<int> patch_;                    // per wide point: its patch's compact id (findSurfaces), else -1
  std::size_t patchCount_ = 0;
  std::vector<std::uint8_t> flatBoard_;       // per patch: flat, bigger than a joint, spread both ways
  std::vector<std::uint8_t> sheet_;           // per point: in a patch that is a sheet (markSheets)
  std::vector<int> parent_;
  std::vector<int> objectOf_;                // per point: its object before splitFailedObjects (-1: none)
  std::vector<std::uint8_t> objectPasses_;   // per object root: its vote passed
  std::vector<int> line_, run_;
  // walk(): the line's runs before gaps (occluders, cracks) are bridged, their points, and per line position
  // the piece starting there (-1: none).
  struct Piece {
    std::size_t from, size;  // their points in piecePoints_
    int firstK, lastK;       // line positions of the first and last point
    int before, beyond;      // the entries before the first and after the last point
  };
  std::vector<Piece> pieces_;
  std::vector<int> piecePoints_, pieceAt_;
  std::vector<std::uint8_t> taken_;
  std::vector<int> lineFirst_, lineLast_;    // walkLines: per line its first and last candidate's row
  std::vector<int> candidates_;              // the points isCandidate holds, ascending
  std::vector<std::uint8_t> candidatePixel_;  // per pixel: it holds a candidate
  // joinCells: per point its join_distance cell (-1: no candidate), per cell its neighbours.
  bool joinCellsBuilt_ = false;
  std::vector<int> joinCellOf_;
  std::vector<std::array<int, 26>> cellNeighbours_;
  std::vector<int> cellHolder_, occupied_;  // joinInSpace's scratch
  // reachCells: per point its joinWithin cell (-1: none), the cells' count, the pairs to compare.
  bool reachBuilt_ = false;
  std::vector<int> reachCellOf_;
  std::size_t reachCellCount_ = 0;
  std::vector<std::pair<int, int>> reachPairs_;
  std::vector<float> arc_;  // length along the open run up to each of its points
  bool joining_ = false;
  bool columns_ = false;  // walking the scan's columns
  bool rowsWalk_ = false;  // walking the scan's rows (the lines beside one are the rows above and below)
  // Runs that show a box's corner or one member-wide face, decided after their direction's walk (settleCorners).
  struct CornerRun {
    std::size_t from, size;  // their points in cornerPoints_
    bool bounded;            // both ends the member's own edges
  };
  std::vector<CornerRun> cornerRuns_;
  std::vector<int> cornerPoints_;
  std::vector<std::uint8_t> narrow_;  // per point: its run along the current direction is member-wide
  float footprint_ = 0;  // pixel footprint per metre of range along the current direction
  float linkScale_ = 0, grazingScale_ = 0;  // link_pixels and kGrazingFootprints footprints of it
  // Hot reads held as plain pointers and values (through the references they are reloaded after
  // every byte store).
  const Eigen::Vector3f* points_ = cloud_.points.data();
  const float* ranges_ = image_.range.data();
  const int* pixels_ = image_.point.data();
  int width_ = image_.width;
  float minLink_ = static_cast<float>(config_.minLink);
};

}  // namespace

ScanImage scanImageOf(const LabelledCloud& cloud, const ScanGrid& grid) {
  ScanImage image;
  const std::size_t n = cloud.points.size();
  image.width = grid.columns;
  image.height = grid.rows;
  image.rowStep = grid.rowStep;
  image.colStep = grid.colStep;
  image.range.assign(n, 0.0f);
  if (grid.organized) image.point.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!cloud.hasReturn(i)) continue;
    image.range[i] = cloud.points[i].norm();
    if (grid.organized) image.point[i] = static_cast<int>(i);
  }
  if (grid.organized) return image;
  // A projected dense cloud: the nearer of two points in a pixel holds it, the other follows
  // its decision.
  image.emptyIsSky = false;
  image.organized = false;
  image.point = grid.pointAt;
  image.pixelOf = grid.pixelOf;
  image.owner.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    if (grid.pixelOf[i] >= 0) image.owner[i] = grid.pointAt[static_cast<std::size_t>(grid.pixelOf[i])];
  return image;
}

std::vector<std::uint8_t> latticeObjects(const LabelledCloud& cloud, const ScanImage& image,
                                         const std::vector<std::uint8_t>& candidate, const ObjectConfig& config) {
  return LatticeVote(cloud, image, candidate, config).run();
}

double slenderShare(const LabelledCloud& cloud, const ScanImage& image, const std::vector<std::uint8_t>& mask,
                    const ObjectConfig& config) {
  return LatticeVote(cloud, image, mask, config).slenderShare();
}

std::vector<std::uint8_t> latticeObjects(const LabelledCloud& cloud, const ScanGrid& grid,
                                         const std::vector<std::uint8_t>& candidate, const ObjectConfig& config) {
  return latticeObjects(cloud, scanImageOf(cloud, grid), candidate, config);
}

double slenderShare(const LabelledCloud& cloud, const ScanGrid& grid, const std::vector<std::uint8_t>& mask,
                    const ObjectConfig& config) {
  return slenderShare(cloud, scanImageOf(cloud, grid), mask, config);
}

}  // namespace trellis::segmenter
