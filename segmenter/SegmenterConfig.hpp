#pragma once
// The segmenter's settings: one plain struct per stage, every field defaulted to the ICINCO 2023
// paper's value, composed into SegmenterConfig. YAML is read (strictly) and written at the edge.
#include <string>

namespace trellis::segmenter {

enum class Implementation { kReference, kFast };

// Coarse stage: voxel grid (RANSAC input only) + RANSAC ground plane; points off the band are
// structure candidates, points in it go to the fine stage.
struct CoarseConfig {
  bool enabled = true;             // false = "without coarse": the fine stage sees the whole cloud
  double voxelLeaf = 0.05;         // m; 0 disables the voxel grid
  double distance = 0.5;           // m; RANSAC inlier distance and near-ground half band
  int iterations = 1000;           // RANSAC cap (PCL stops earlier at 0.99 confidence)
  bool optimizeCoefficients = true;
  // Improved plane choice (all off = the paper). Hypotheses are ranked by the surface AREA that
  // supports them (each voxel weighs max(leaf^2, range^2 x pixel solid angle)) instead of the
  // sample count, which the scan's 1/range^2 density biases towards near beams; minus the area on
  // the plane's minority side, so the winner has the scene on one side; counted in a thinner band.
  bool areaWeighted = false;
  bool oneSidedScore = false;
  double scoreDistance = 0.0;      // m; inlier band for scoring hypotheses (0 = `distance`)
  int scoreSamples = 0;            // improved scores on this many random voxels (0 = all)
  // Near-ground half band from the ground's own roughness: band_sigmas x robust sigma (MAD) of
  // the residuals within `distance`, clamped to [min_band, distance]. Off = `distance`.
  bool adaptiveBand = false;
  double bandSigmas = 4.0;
  double minBand = 0.05;           // m
  // Improved: a plane whose band looks like a lattice face is no ground (GroundChoice.hpp).
  bool rejectLatticePlanes = false;
  int planeAttempts = 3;
  // Improved: the split's band from the ground's LOCAL roughness instead: band_sigmas x robust
  // sigma of near-ground points' distances to the plane through their own flood.normals_k
  // nearest returns, within [min_band, the adaptive band]. Rolling terrain is smooth locally, so
  // its band stays thin and members lying on it leave the band; the flood takes the terrain that
  // leaves it. The plane check (reject_lattice_planes) keeps the adaptive band.
  bool localBand = false;
};

enum class ClusterTest { kRatio, kModule, kHybrid };

// Fine stage: normals, region growing (PCL semantics), PCA test per cluster.
struct FineConfig {
  bool enabled = true;  // false = "without fine": coarse (+ density) only
  int normalsK = 30;
  double smoothnessDeg = 10.0;      // max angle between neighbouring normals
  double curvatureThreshold = 1.0;  // seeds stop growing above it (PCL curvature <= 1/3: never)
  int neighbours = 10;              // region-growing neighbourhood (k nearest, self included)
  int minClusterSize = 50;
  int maxClusterSize = 25000;
  ClusterTest test = ClusterTest::kHybrid;
  double maxRatio = 0.4;   // lambda1 / lambda2 <= this passes (bar width / band)
  double maxModule = 0.5;  // m; largest extent along the principal axes < this passes
};

// Improved only: keep the structure candidates whose connected object is a lattice, i.e. mostly
// slender surfaces (segmenter/LatticeObjects.hpp): tree crowns, thick trunks and hillsides are not.
struct ObjectConfig {
  bool enabled = false;
  // A point is slender when its surface, followed across the range image in one of four
  // directions, is at most this wide (or two pixels, if wider at its range), or up to sqrt(2) x
  // this when the run shows a box's corner (two flat faces, each at most this wide): the widest
  // member section, 0.4 m (a 0.4 m box across its diagonal: 0.57 m).
  double maxMemberWidth = 0.4;        // m
  double minSlenderFraction = 0.5;    // objects with fewer slender points are not structure
  // An object within sqrt(2) x max_member_width (a member's section) of one line is a lone
  // member (a post, a wire, a person), not a lattice.
  bool rejectLoneMembers = true;
  // Neighbouring pixels are one surface within max(min_link, link_pixels x pixel footprint).
  double linkPixels = 3.0;
  double minLink = 0.1;               // m
  double joinDistance = 0.3;          // m; pieces of one object split by occlusion joined in 3D
  // Clouds whose sensor is unknown (no dataset.yaml): the grid a dense one is projected onto,
  // and (lidar_height, beam_radius) where the beams start, for organized ones too.
  int columns = 512;
  int rows = 128;
  double verticalFovDeg = 45.0;       // rows spread evenly over +-fov/2
  double lidarHeight = 0.03618;       // m: the beams' origin above the cloud's frame (OS1: 36.18 mm)
  double beamRadius = 0.015806;       // m: ...and off its axis (OS1: 15.806 mm)
  // A line's pieces on either side of an occluder in front of them, or of a one-pixel crack seen
  // through them, are one run when they lie on one line: the gap does not end the surface.
  bool bridgeGaps = false;
};

// Improved only: structure reaches down into the near-ground band over steep surfaces (a post's
// foot, the side of a bar lying on the ground), where the paper's fine stage needed clusters of
// 50 points narrower than 0.5 m. Grown from structure within `reach` above the band.
struct FeetConfig {
  bool enabled = false;
  double minSteepDeg = 45.0;    // band points on surfaces closer to vertical than to horizontal join
  double smoothnessDeg = 30.0;  // normal within this of the point grown from
  double reach = 0.3;           // m above the band
  int neighbours = 10;          // growth neighbourhood (k nearest returns)
  int normalsK = 10;            // small, so a face's normal 2 cm above the ground is its own
};

// Improved only: the ground is not a plane (rolling terrain leaves the band), but it is smooth and
// connected to the band. Candidates reached from the near-ground points by a flood over smooth
// (normals within smoothness_deg of each other), gently sloped (normal within max_slope_deg of
// the plane's) neighbours are ground. A bar's foot is a 90 deg crease, so the flood stops there.
struct FloodConfig {
  bool enabled = false;
  double maxSlopeDeg = 30.0;
  double smoothnessDeg = 10.0;
  int neighbours = 10;  // flood neighbourhood (k nearest returns)
  int normalsK = 30;    // normals of the flooded points
  // A flooded candidate lies on the surface of the point it is reached from: within the
  // near-ground band of the plane through that point's normal neighbourhood (the ground is no
  // rougher between neighbours than its band), so a member lying on the ground, whose normal may
  // be the ground's, is not flooded. Off = normals only.
  bool onSurface = false;
  // The ground as a surface over cells of this size (m; 0 = off): candidates on the surface the
  // ground around them spans (within surface_sigmas of its fit error) are ground, and flood
  // further - terrain seen through a lattice, cut off in the scan by the members in front of it.
  double groundCell = 0.0;
  double surfaceSigmas = 4.0;
  // ...and whose normal is within this of the plane's: closer to horizontal than to vertical
  // (feet.min_steep_deg's divide between ground and wall). The surface test, not the normal,
  // tells a member from the ground here, so it may take steeper terrain than the flood does.
  double surfaceMaxSlopeDeg = 45.0;
};

// Density filter last: radius outlier removal on the structure points.
struct DensityConfig {
  bool enabled = true;
  double radius = 0.1;     // m
  int minNeighbours = 5;   // neighbours (not counting the point) needed to stay structure
  // Range-adaptive radius: radius = max(radius, rangeFactor * range * column spacing)
  // so the filter means "isolated in the scan" at every range instead of gating at ~8 m.
  bool rangeAdaptive = false;
  double rangeFactor = 2.5;  // multiples of the sensor's column spacing at the point's range
  int columns = 0;           // column count for the spacing; 0 = the scan grid's (ScanGrid.hpp)
};

// The fast implementation's shared neighbourhood on organized scans (range-image windows) and
// whether the fine stage's neighbours are exact.
struct FastConfig {
  double nearestHalfDeg = 2.1;  // half window for k-nearest queries (~13 x 7 pixels at 512 cols)
  double radiusHalfDeg = 6.0;   // largest half window a radius count may scan
  // 3D distance check of window neighbours: at most max(min_distance, distance_columns x the
  // column spacing at the point's range) away (depth edges are cut, surfaces kept).
  double distanceColumns = 3.0;
  double minDistance = 0.1;  // m
  // The fine stage's neighbours (normals' k, region growing's first `neighbours` of them): the
  // exact k nearest within the near-ground points, nearest first - pcl::KdTree's answer, so the
  // fine stage labels what the reference does (true) - or the first k of the k-nearest window in
  // angular order (false: about half the fine stage's time, not PCL's neighbourhoods).
  bool exactNeighbours = true;
  // Dense (unorganized) clouds: projected onto their scan grid and searched like a range image
  // (true), or one kd-tree over the returns (false: for point sets that are not one lidar scan).
  bool projectDense = true;
  // The coarse split (voxel grid + RANSAC) by PCL's own classes, as the reference runs it, so
  // both implementations fit the same plane (true: the paper's configs, whose point is the same
  // answers), or by Trellis's hash-table voxels and vectorised RANSAC (false: ~7 ms faster, own
  // hypotheses - where the ground is ambiguous it can fit another plane than PCL).
  bool pclGround = false;
};

struct SegmenterConfig {
  std::string name = "hybrid";
  Implementation implementation = Implementation::kFast;
  CoarseConfig coarse;
  FineConfig fine;
  FloodConfig flood;
  ObjectConfig objects;
  FeetConfig feet;
  DensityConfig density;
  FastConfig fast;
};

// Reads a config file; every problem (missing file, bad value, unknown key) throws trellis::Error
// naming FILE:LINE.
SegmenterConfig loadSegmenterConfig(const std::string& path);
// The resolved config as YAML that loadSegmenterConfig reads back to the same values.
std::string toYaml(const SegmenterConfig& config);

const char* implementationName(Implementation i);
Implementation parseImplementation(const std::string& text);  // throws trellis::Error
const char* clusterTestName(ClusterTest t);

}  // namespace trellis::segmenter
