#include "trellis/segmenter/SegmenterConfig.hpp"

#include <sstream>

#include "trellis/core/Error.hpp"
#include "trellis/core/Yaml.hpp"

namespace trellis::segmenter {

const char* implementationName(Implementation i) {
  return i == Implementation::kReference ? "reference" : "fast";
}

Implementation parseImplementation(const std::string& text) {
  if (text == "reference") return Implementation::kReference;
  if (text == "fast") return Implementation::kFast;
  throw Error("implementation must be 'reference' or 'fast', not '" + text + "'");
}

const char* clusterTestName(ClusterTest t) {
  switch (t) {
    case ClusterTest::kRatio: return "ratio";
    case ClusterTest::kModule: return "module";
    case ClusterTest::kHybrid: return "hybrid";
  }
  return "hybrid";
}

namespace {

int positiveInt(YamlMap& map, const std::string& key, int fallback) {
  const YAML::Node n = map.child(key);
  if (!n) return fallback;
  const long long v = map.asInteger(n, key);
  if (v < 1 || v > 100000000) map.fail(n, "'" + key + "' must be a whole number >= 1");
  return static_cast<int>(v);
}

int nonNegativeInt(YamlMap& map, const std::string& key, int fallback) {
  const YAML::Node n = map.child(key);
  if (!n) return fallback;
  const long long v = map.asInteger(n, key);
  if (v < 0 || v > 100000000) map.fail(n, "'" + key + "' must be a whole number >= 0");
  return static_cast<int>(v);
}

double nonNegative(YamlMap& map, const std::string& key, double fallback) {
  const YAML::Node n = map.child(key);
  if (!n) return fallback;
  const double v = map.asNumber(n, key);
  if (v < 0) map.fail(n, "'" + key + "' must be >= 0");
  return v;
}

double positive(YamlMap& map, const std::string& key, double fallback) {
  const YAML::Node n = map.child(key);
  if (!n) return fallback;
  const double v = map.asNumber(n, key);
  if (v <= 0) map.fail(n, "'" + key + "' must be > 0");
  return v;
}

// Cell sizes: the cell arithmetic (floor(p / leaf) as int64) stays exact for coordinates up to the
// 1e6 m the cloud reader keeps with cells of at least 1 mm.
double cellSize(YamlMap& map, const std::string& key, double fallback, bool zeroAllowed) {
  const YAML::Node n = map.child(key);
  if (!n) return fallback;
  const double v = map.asNumber(n, key);
  if (!(v >= 0.001 || (zeroAllowed && v == 0)))
    map.fail(n, "'" + key + "' must be at least 0.001 m" + (zeroAllowed ? " (or 0 = off)" : ""));
  return v;
}

// Sections are optional; an absent one keeps its defaults.
template <typename ReadSection>
void section(YamlMap& top, const std::string& key, ReadSection read) {
  const YAML::Node n = top.child(key);
  if (!n) return;
  YamlMap map(n, top.file(), "segmenter '" + key + "' section");
  read(map);
  map.finish();
}

void readCoarse(YamlMap& m, CoarseConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.voxelLeaf = cellSize(m, "voxel_leaf", c.voxelLeaf, true);
  c.distance = positive(m, "distance", c.distance);
  c.iterations = positiveInt(m, "iterations", c.iterations);
  c.optimizeCoefficients = m.boolean("optimize_coefficients", c.optimizeCoefficients);
  c.areaWeighted = m.boolean("area_weighted", c.areaWeighted);
  c.oneSidedScore = m.boolean("one_sided_score", c.oneSidedScore);
  c.scoreDistance = nonNegative(m, "score_distance", c.scoreDistance);
  c.scoreSamples = nonNegativeInt(m, "score_samples", c.scoreSamples);
  c.rejectLatticePlanes = m.boolean("reject_lattice_planes", c.rejectLatticePlanes);
  c.planeAttempts = positiveInt(m, "plane_attempts", c.planeAttempts);
  c.adaptiveBand = m.boolean("adaptive_band", c.adaptiveBand);
  c.bandSigmas = positive(m, "band_sigmas", c.bandSigmas);
  c.minBand = positive(m, "min_band", c.minBand);
  c.localBand = m.boolean("local_band", c.localBand);
}

void readFine(YamlMap& m, FineConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.normalsK = positiveInt(m, "normals_k", c.normalsK);
  if (c.normalsK < 3) m.fail(m.child("normals_k"), "'normals_k' must be >= 3");
  c.smoothnessDeg = positive(m, "smoothness_deg", c.smoothnessDeg);
  c.curvatureThreshold = nonNegative(m, "curvature_threshold", c.curvatureThreshold);
  c.neighbours = positiveInt(m, "neighbours", c.neighbours);
  c.minClusterSize = positiveInt(m, "min_cluster_size", c.minClusterSize);
  c.maxClusterSize = positiveInt(m, "max_cluster_size", c.maxClusterSize);
  if (c.maxClusterSize < c.minClusterSize)
    m.fail(m.child("max_cluster_size"), "'max_cluster_size' must be >= 'min_cluster_size'");
  const YAML::Node test = m.child("test");
  if (test) {
    const std::string t = test.IsScalar() ? test.Scalar() : "";
    if (t == "ratio") c.test = ClusterTest::kRatio;
    else if (t == "module") c.test = ClusterTest::kModule;
    else if (t == "hybrid") c.test = ClusterTest::kHybrid;
    else m.fail(test, "'test' must be ratio, module or hybrid");
  }
  c.maxRatio = positive(m, "max_ratio", c.maxRatio);
  c.maxModule = positive(m, "max_module", c.maxModule);
}

void readObjects(YamlMap& m, ObjectConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.maxMemberWidth = positive(m, "max_member_width", c.maxMemberWidth);
  c.minSlenderFraction = positive(m, "min_slender_fraction", c.minSlenderFraction);
  if (c.minSlenderFraction > 1)
    m.fail(m.child("min_slender_fraction"), "'min_slender_fraction' must be in (0, 1]");
  c.rejectLoneMembers = m.boolean("reject_lone_members", c.rejectLoneMembers);
  c.bridgeGaps = m.boolean("bridge_gaps", c.bridgeGaps);
  c.linkPixels = positive(m, "link_pixels", c.linkPixels);
  c.minLink = positive(m, "min_link", c.minLink);
  c.joinDistance = cellSize(m, "join_distance", c.joinDistance, false);
  c.columns = positiveInt(m, "columns", c.columns);
  if (c.columns > 16384) m.fail(m.child("columns"), "'columns' must be 1..16384");
  c.rows = positiveInt(m, "rows", c.rows);
  if (c.rows < 2 || c.rows > 65535) m.fail(m.child("rows"), "'rows' must be 2..65535");
  // The grid a dense cloud is projected onto is allocated whole (as a sensor's frame is).
  constexpr long long kMaxGridPixels = 1LL << 22;
  if (static_cast<long long>(c.rows) * c.columns > kMaxGridPixels)
    m.fail(m.child("rows"), "'rows' x 'columns' must be at most " + std::to_string(kMaxGridPixels) + " pixels");
  c.verticalFovDeg = positive(m, "vertical_fov_deg", c.verticalFovDeg);
  c.lidarHeight = m.number("lidar_height", c.lidarHeight);
  c.beamRadius = nonNegative(m, "beam_radius", c.beamRadius);
}

void readFeet(YamlMap& m, FeetConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.minSteepDeg = positive(m, "min_steep_deg", c.minSteepDeg);
  c.smoothnessDeg = positive(m, "smoothness_deg", c.smoothnessDeg);
  c.reach = positive(m, "reach", c.reach);
  c.neighbours = positiveInt(m, "neighbours", c.neighbours);
  c.normalsK = positiveInt(m, "normals_k", c.normalsK);
  if (c.normalsK < 3) m.fail(m.child("normals_k"), "'normals_k' must be >= 3");
}

void readFlood(YamlMap& m, FloodConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.maxSlopeDeg = positive(m, "max_slope_deg", c.maxSlopeDeg);
  c.smoothnessDeg = positive(m, "smoothness_deg", c.smoothnessDeg);
  c.neighbours = positiveInt(m, "neighbours", c.neighbours);
  c.normalsK = positiveInt(m, "normals_k", c.normalsK);
  if (c.normalsK < 3) m.fail(m.child("normals_k"), "'normals_k' must be >= 3");
  c.onSurface = m.boolean("on_surface", c.onSurface);
  c.groundCell = nonNegative(m, "ground_cell", c.groundCell);
  c.surfaceSigmas = positive(m, "surface_sigmas", c.surfaceSigmas);
  c.surfaceMaxSlopeDeg = positive(m, "surface_max_slope_deg", c.surfaceMaxSlopeDeg);
}

void readDensity(YamlMap& m, DensityConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.radius = positive(m, "radius", c.radius);
  c.minNeighbours = positiveInt(m, "min_neighbours", c.minNeighbours);
  c.rangeAdaptive = m.boolean("range_adaptive", c.rangeAdaptive);
  c.rangeFactor = positive(m, "range_factor", c.rangeFactor);
  const YAML::Node cols = m.child("columns");
  if (cols) {
    const long long v = m.asInteger(cols, "columns");
    if (v < 0 || v > 100000) m.fail(cols, "'columns' must be 0 (the scan grid's) or a column count");
    c.columns = static_cast<int>(v);
  }
}

void readFast(YamlMap& m, FastConfig& c) {
  c.nearestHalfDeg = positive(m, "nearest_window_deg", c.nearestHalfDeg);
  c.radiusHalfDeg = positive(m, "radius_window_deg", c.radiusHalfDeg);
  c.distanceColumns = positive(m, "distance_columns", c.distanceColumns);
  c.minDistance = positive(m, "min_distance", c.minDistance);
  c.exactNeighbours = m.boolean("exact_neighbours", c.exactNeighbours);
  c.projectDense = m.boolean("project_dense", c.projectDense);
  c.pclGround = m.boolean("pcl_ground", c.pclGround);
}

}  // namespace

SegmenterConfig loadSegmenterConfig(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  if (!root || root.IsNull()) throw Error(path + ": empty segmenter config");
  YamlMap top(root, path, "segmenter config");
  SegmenterConfig config;
  config.name = top.text("name", config.name);
  const YAML::Node impl = top.child("implementation");
  if (impl) {
    try {
      config.implementation = parseImplementation(impl.IsScalar() ? impl.Scalar() : "");
    } catch (const Error& e) {
      top.fail(impl, e.what());
    }
  }
  section(top, "coarse", [&](YamlMap& m) { readCoarse(m, config.coarse); });
  section(top, "fine", [&](YamlMap& m) { readFine(m, config.fine); });
  section(top, "flood", [&](YamlMap& m) { readFlood(m, config.flood); });
  section(top, "objects", [&](YamlMap& m) { readObjects(m, config.objects); });
  section(top, "feet", [&](YamlMap& m) { readFeet(m, config.feet); });
  section(top, "density", [&](YamlMap& m) { readDensity(m, config.density); });
  section(top, "fast", [&](YamlMap& m) { readFast(m, config.fast); });
  top.finish();
  return config;
}

std::string toYaml(const SegmenterConfig& c) {
  std::ostringstream out;
  out.precision(10);
  const auto b = [](bool v) { return v ? "true" : "false"; };
  out << "name: " << c.name << "\n"
      << "implementation: " << implementationName(c.implementation) << "\n"
      << "coarse:\n"
      << "  enabled: " << b(c.coarse.enabled) << "\n"
      << "  voxel_leaf: " << c.coarse.voxelLeaf << "\n"
      << "  distance: " << c.coarse.distance << "\n"
      << "  iterations: " << c.coarse.iterations << "\n"
      << "  optimize_coefficients: " << b(c.coarse.optimizeCoefficients) << "\n"
      << "  area_weighted: " << b(c.coarse.areaWeighted) << "\n"
      << "  one_sided_score: " << b(c.coarse.oneSidedScore) << "\n"
      << "  score_distance: " << c.coarse.scoreDistance << "\n"
      << "  score_samples: " << c.coarse.scoreSamples << "\n"
      << "  adaptive_band: " << b(c.coarse.adaptiveBand) << "\n"
      << "  band_sigmas: " << c.coarse.bandSigmas << "\n"
      << "  min_band: " << c.coarse.minBand << "\n"
      << "  local_band: " << b(c.coarse.localBand) << "\n"
      << "  reject_lattice_planes: " << b(c.coarse.rejectLatticePlanes) << "\n"
      << "  plane_attempts: " << c.coarse.planeAttempts << "\n"
      << "fine:\n"
      << "  enabled: " << b(c.fine.enabled) << "\n"
      << "  normals_k: " << c.fine.normalsK << "\n"
      << "  smoothness_deg: " << c.fine.smoothnessDeg << "\n"
      << "  curvature_threshold: " << c.fine.curvatureThreshold << "\n"
      << "  neighbours: " << c.fine.neighbours << "\n"
      << "  min_cluster_size: " << c.fine.minClusterSize << "\n"
      << "  max_cluster_size: " << c.fine.maxClusterSize << "\n"
      << "  test: " << clusterTestName(c.fine.test) << "\n"
      << "  max_ratio: " << c.fine.maxRatio << "\n"
      << "  max_module: " << c.fine.maxModule << "\n"
      << "flood:\n"
      << "  enabled: " << b(c.flood.enabled) << "\n"
      << "  max_slope_deg: " << c.flood.maxSlopeDeg << "\n"
      << "  smoothness_deg: " << c.flood.smoothnessDeg << "\n"
      << "  neighbours: " << c.flood.neighbours << "\n"
      << "  normals_k: " << c.flood.normalsK << "\n"
      << "  on_surface: " << b(c.flood.onSurface) << "\n"
      << "  ground_cell: " << c.flood.groundCell << "\n"
      << "  surface_sigmas: " << c.flood.surfaceSigmas << "\n"
      << "  surface_max_slope_deg: " << c.flood.surfaceMaxSlopeDeg << "\n"
      << "objects:\n"
      << "  enabled: " << b(c.objects.enabled) << "\n"
      << "  max_member_width: " << c.objects.maxMemberWidth << "\n"
      << "  min_slender_fraction: " << c.objects.minSlenderFraction << "\n"
      << "  reject_lone_members: " << b(c.objects.rejectLoneMembers) << "\n"
      << "  bridge_gaps: " << b(c.objects.bridgeGaps) << "\n"
      << "  link_pixels: " << c.objects.linkPixels << "\n"
      << "  min_link: " << c.objects.minLink << "\n"
      << "  join_distance: " << c.objects.joinDistance << "\n"
      << "  columns: " << c.objects.columns << "\n"
      << "  rows: " << c.objects.rows << "\n"
      << "  vertical_fov_deg: " << c.objects.verticalFovDeg << "\n"
      << "  lidar_height: " << c.objects.lidarHeight << "\n"
      << "  beam_radius: " << c.objects.beamRadius << "\n"
      << "feet:\n"
      << "  enabled: " << b(c.feet.enabled) << "\n"
      << "  min_steep_deg: " << c.feet.minSteepDeg << "\n"
      << "  smoothness_deg: " << c.feet.smoothnessDeg << "\n"
      << "  reach: " << c.feet.reach << "\n"
      << "  neighbours: " << c.feet.neighbours << "\n"
      << "  normals_k: " << c.feet.normalsK << "\n"
      << "density:\n"
      << "  enabled: " << b(c.density.enabled) << "\n"
      << "  radius: " << c.density.radius << "\n"
      << "  min_neighbours: " << c.density.minNeighbours << "\n"
      << "  range_adaptive: " << b(c.density.rangeAdaptive) << "\n"
      << "  range_factor: " << c.density.rangeFactor << "\n"
      << "  columns: " << c.density.columns << "\n"
      << "fast:\n"
      << "  nearest_window_deg: " << c.fast.nearestHalfDeg << "\n"
      << "  radius_window_deg: " << c.fast.radiusHalfDeg << "\n"
      << "  distance_columns: " << c.fast.distanceColumns << "\n"
      << "  min_distance: " << c.fast.minDistance << "\n"
      << "  exact_neighbours: " << b(c.fast.exactNeighbours) << "\n"
      << "  project_dense: " << b(c.fast.projectDense) << "\n"
      << "  pcl_ground: " << b(c.fast.pclGround) << "\n";
  return out.str();
}

}  // namespace trellis::segmenter
