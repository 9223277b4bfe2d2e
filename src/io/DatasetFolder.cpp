#include "trellis/io/DatasetFolder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <tuple>

#include "trellis/core/Error.hpp"
#include "trellis/core/Yaml.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/Json.hpp"
#include "trellis/io/Manifest.hpp"

namespace fs = std::filesystem;

namespace trellis {

namespace {

constexpr const char* kFrames[] = {"sensor", "lidar"};
constexpr const char* kLayouts[] = {"organized", "dense"};
constexpr const char* kColumnOrders[] = {"destaggered", "staggered"};
constexpr const char* kEncodings[] = {"binary", "binary_compressed", "ascii"};

// A scalar as a plain YAML scalar when that reads back unchanged, else double-quoted (JSON's
// escapes are valid YAML). Paths and names as generate has always written them stay plain.
std::string scalar(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_of("\"'#,[]{}&*!|>%@`\\") == std::string::npos &&
                     text.find(": ") == std::string::npos && text.back() != ':' && text.front() != ' ' &&
                     text.back() != ' ' && text.front() != '-' && text.front() != '?' &&
                     std::none_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  return plain ? text : jsonString(text);
}

// A literal block scalar ("key: |"), every line indented by two spaces, that reads back as
// exactly `text`. The common case (one final newline) is plain "|", as generate has always
// written it; otherwise the chomping is stated ("|-" none, "|+" several), and the indentation
// ("|2") when the text starts with a space, which YAML would take for its own indentation.
std::string block(const std::string& key, const std::string& text) {
  std::size_t finalNewlines = 0;
  while (finalNewlines < text.size() && text[text.size() - 1 - finalNewlines] == '\n') ++finalNewlines;
  const std::size_t first = text.find_first_not_of('\n');
  std::string header = key + ": |";
  if (first != std::string::npos && text[first] == ' ') header += "2";
  if (finalNewlines == 0) header += "-";
  if (finalNewlines > 1) header += "+";
  std::string out = header + "\n  ";
  for (const char c : text) {
    out += c;
    if (c == '\n') out += "  ";
  }
  // The "  " after the final newline makes one more (blank) line: clipped and stripped
  // chomping drop it, kept chomping would count it.
  if (finalNewlines > 1) out.resize(out.size() - 2);
  return finalNewlines > 1 ? out : out + "\n";
}

template <std::size_t N>
std::string oneOf(YamlMap& map, const std::string& key, const char* const (&choices)[N], const std::string& fallback) {
  const std::string value = map.text(key, fallback);
  std::string names;
  for (const char* choice : choices) {
    if (value == choice) return value;
    names += (names.empty() ? "" : ", ") + std::string(choice);
  }
  map.fail(map.child(key), "'" + key + "' must be one of " + names + " (got '" + value + "')");
}

std::uint64_t unsignedValue(YamlMap& map, const std::string& key, std::uint64_t fallback) {
  const YAML::Node n = map.child(key);
  if (!n) return fallback;
  std::uint64_t value = 0;
  if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-' || !YAML::convert<std::uint64_t>::decode(n, value))
    map.fail(n, "'" + key + "' must be a whole number >= 0");
  return value;
}

// A class name or id 1..6 (0 marks unlabelled points and cannot be positive).
SemanticClass positiveClass(const YamlMap& map, const YAML::Node& item) {
  const std::string text = item.IsScalar() ? item.Scalar() : std::string();
  SemanticClass parsed{};
  if (parseClassName(text.c_str(), parsed) && parsed != SemanticClass::kNone) return parsed;
  char* end = nullptr;
  errno = 0;
  const long id = std::strtol(text.c_str(), &end, 10);
  if (!text.empty() && errno == 0 && *end == '\0' && id > 0 && id < kClassCount) return static_cast<SemanticClass>(id);
  map.fail(item, "positive_classes: '" + text +
                     "' is neither a class name (ground, structure, parallelepiped, tree, robot, other) nor an id 1-6");
}

}  // namespace

bool DatasetInfo::operator==(const DatasetInfo& o) const {
  const auto fields = [](const DatasetInfo& d) {
    return std::tie(d.tool, d.scenePath, d.sceneName, d.sensorPath, d.sensorName, d.seed, d.count, d.frame, d.layout,
                    d.columnOrder, d.encoding, d.kitti, d.previews, d.positiveClasses, d.sceneFile, d.sensorFile,
                    d.sensorMetadataFile, d.sceneInputs);
  };
  return fields(*this) == fields(o);
}

std::vector<std::string> datasetDifferences(const DatasetInfo& held, const DatasetInfo& asked) {
  std::vector<std::string> differences;
  const auto differ = [&](const std::string& what, const std::string& here, const std::string& wanted) {
    if (here != wanted) differences.push_back(what + " " + here + " here, " + wanted + " asked");
  };
  const auto yesNo = [](bool b) { return std::string(b ? "true" : "false"); };
  // An input file counts by its contents; its path only names it in the message.
  const auto file = [&](const std::string& what, const std::string& heldPath, const std::string& askedPath,
                        const std::string& heldText, const std::string& askedText) {
    if (heldText == askedText) return;
    differences.push_back(heldPath == askedPath ? what + " " + askedPath + " has changed since this folder was made"
                                                : what + " " + heldPath + " here, " + askedPath + " asked");
  };
  differ("tool", held.tool, asked.tool);
  file("scene", held.scenePath, asked.scenePath, held.sceneFile, asked.sceneFile);
  if (held.sceneInputsKnown && asked.sceneInputsKnown && held.sceneInputs != asked.sceneInputs) {
    std::string changed;
    for (const auto& wanted : asked.sceneInputs)
      if (std::find(held.sceneInputs.begin(), held.sceneInputs.end(), wanted) == held.sceneInputs.end())
        changed += (changed.empty() ? "" : ", ") + wanted.path;
    for (const auto& had : held.sceneInputs)
      if (std::none_of(asked.sceneInputs.begin(), asked.sceneInputs.end(),
                       [&](const DatasetInfo::Input& i) { return i.path == had.path; }))
        changed += (changed.empty() ? "" : ", ") + had.path;
    differences.push_back("the scene's input files (" + changed + ") have changed since this folder was made");
  }
  file("sensor", held.sensorPath, asked.sensorPath, held.sensorFile + held.sensorMetadataFile,
       asked.sensorFile + asked.sensorMetadataFile);
  differ("seed", std::to_string(held.seed), std::to_string(asked.seed));
  differ("count", std::to_string(held.count), std::to_string(asked.count));
  differ("frame", held.frame, asked.frame);
  differ("layout", held.layout, asked.layout);
  differ("order", held.columnOrder, asked.columnOrder);
  differ("encoding", held.encoding, asked.encoding);
  differ("kitti", yesNo(held.kitti), yesNo(asked.kitti));
  differ("previews", yesNo(held.previews), yesNo(asked.previews));
  if (held.positiveClasses != asked.positiveClasses) differences.push_back("positive classes differ");
  return differences;
}

std::string formatDatasetYaml(const DatasetInfo& d) {
  std::string y = "# Written by trellis generate. Cloud i is a pure function of (scene, sensor, seed, i).\n";
  y += "tool: " + scalar(d.tool) + "\n";
  y += "scene: " + scalar(d.scenePath) + "\n";
  y += "scene_name: " + jsonString(d.sceneName) + "\n";
  y += "sensor: " + scalar(d.sensorPath) + "\n";
  y += "sensor_name: " + jsonString(d.sensorName) + "\n";
  y += "seed: " + std::to_string(d.seed) + "\n";
  y += "count: " + std::to_string(d.count) + "\n";
  y += "frame: " + d.frame + "\n";
  y += "layout: " + d.layout + "\n";
  y += "column_order: " + d.columnOrder + "\n";
  y += "encoding: " + d.encoding + "\n";
  y += std::string("kitti: ") + (d.kitti ? "true" : "false") + "\n";
  y += std::string("previews: ") + (d.previews ? "true" : "false") + "\n";
  y += "classes:\n";
  for (int c = 0; c < kClassCount; ++c)
    y += "  " + std::to_string(c) + ": " + className(static_cast<SemanticClass>(c)) + "\n";
  y += "positive_classes: [";
  for (std::size_t i = 0; i < d.positiveClasses.size(); ++i)
    y += (i ? ", " : "") + std::string(className(d.positiveClasses[i]));
  y += "]\n";
  // Written only when there are some, so that a scene without meshes keeps the layout generate
  // has always written; an absent key is then "nothing to compare".
  if (!d.sceneInputs.empty()) {
    y += "# The files the scene reads besides itself, by content (paths from the scene's folder):\n";
    y += "scene_inputs:\n";
    for (const auto& input : d.sceneInputs) y += "  - path: " + scalar(input.path) + "\n    sha256: " + input.sha256 + "\n";
  }
  y += "# The scene and sensor files as they were read:\n";
  y += block("scene_file", d.sceneFile);
  y += block("sensor_file", d.sensorFile);
  if (!d.sensorMetadataFile.empty()) y += block("sensor_metadata_file", d.sensorMetadataFile);
  return y;
}

void writeDatasetYaml(const fs::path& dir, const DatasetInfo& info) {
  writeFileAtomically((dir / kDatasetYamlFile).string(), formatDatasetYaml(info));
}

DatasetInfo readDatasetYaml(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  YamlMap top(root, path, "dataset.yaml");
  DatasetInfo d;
  d.tool = top.text("tool", d.tool);
  d.scenePath = top.text("scene", d.scenePath);
  d.sceneName = top.text("scene_name", d.sceneName);
  d.sensorPath = top.text("sensor", d.sensorPath);
  d.sensorName = top.text("sensor_name", d.sensorName);
  d.seed = unsignedValue(top, "seed", d.seed);
  d.count = unsignedValue(top, "count", d.count);
  d.frame = oneOf(top, "frame", kFrames, d.frame);
  d.layout = oneOf(top, "layout", kLayouts, d.layout);
  d.columnOrder = oneOf(top, "column_order", kColumnOrders, d.columnOrder);
  d.encoding = oneOf(top, "encoding", kEncodings, d.encoding);
  d.kitti = top.boolean("kitti", d.kitti);
  d.previews = top.boolean("previews", d.previews);
  if (const YAML::Node classes = top.child("classes")) {
    // The ids in the clouds mean what this map says; a dataset numbered otherwise cannot be
    // scored by this Trellis without saying so.
    bool same = classes.IsMap() && classes.size() == static_cast<std::size_t>(kClassCount);
    for (int c = 0; same && c < kClassCount; ++c) {
      const YAML::Node name = classes[std::to_string(c)];
      same = name && name.IsScalar() && name.Scalar() == className(static_cast<SemanticClass>(c));
    }
    if (!same) top.fail(classes, "'classes' differs from Trellis's class ids (0 none, 1 ground, 2 structure, "
                                 "3 parallelepiped, 4 tree, 5 robot, 6 other)");
  }
  if (const YAML::Node list = top.child("positive_classes")) {
    if (!list.IsSequence() || list.size() == 0)
      top.fail(list, "positive_classes must be a list of class names or ids, e.g. [structure]");
    d.positiveClasses.clear();
    for (const YAML::Node& item : list) {
      const SemanticClass c = positiveClass(top, item);
      if (std::find(d.positiveClasses.begin(), d.positiveClasses.end(), c) == d.positiveClasses.end())
        d.positiveClasses.push_back(c);
    }
  }
  d.sceneInputsKnown = top.has("scene_inputs");
  if (const YAML::Node inputs = top.child("scene_inputs")) {
    if (!inputs.IsSequence()) top.fail(inputs, "'scene_inputs' must be a list of {path, sha256}");
    for (const YAML::Node& item : inputs) {
      YamlMap input(item, path, "a scene input");
      DatasetInfo::Input read{input.requireText("path"), input.requireText("sha256")};
      input.finish();
      d.sceneInputs.push_back(read);
    }
  }
  d.sceneFile = top.text("scene_file", d.sceneFile);
  d.sensorFile = top.text("sensor_file", d.sensorFile);
  d.sensorMetadataFile = top.text("sensor_metadata_file", d.sensorMetadataFile);
  top.finish();
  return d;
}

std::optional<DatasetInfo> readDatasetInfo(const fs::path& dir) {
  const fs::path path = dir / kDatasetYamlFile;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  return readDatasetYaml(path.string());
}

fs::path cloudFolderOf(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / kCloudsFolder, ec) ? dir / kCloudsFolder : dir;
}

CloudListing listDatasetClouds(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": no such folder");
  const fs::path manifest = dir / kManifestFile;
  if (!fs::is_regular_file(manifest, ec)) return {listClouds(dir), ""};
  CloudListing listing;
  listing.manifest = manifest.string();
  for (const CloudRecord& record : readManifest(listing.manifest))
    for (const auto& file : record.files) {
      const fs::path path = dir / file.first;
      if (path.extension() != ".pcd" || *fs::path(file.first).begin() == kSecondReturnFolder) continue;
      if (!fs::is_regular_file(path, ec))
        throw Error(path.string() + ": listed in " + listing.manifest +
                    " but missing (trellis generate --resume with the same options remakes it)");
      listing.clouds.push_back(path);
    }
  if (listing.clouds.empty()) throw Error(listing.manifest + ": lists no .pcd clouds");
  std::sort(listing.clouds.begin(), listing.clouds.end());
  return listing;
}

std::vector<fs::path> listClouds(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": no such folder");
  if (fs::is_regular_file(dir / kManifestFile, ec)) return listDatasetClouds(dir).clouds;
  const fs::path folder = cloudFolderOf(dir);
  std::vector<fs::path> clouds;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".pcd" && it->is_regular_file(ec)) clouds.push_back(it->path());
  if (ec) throw Error(folder.string() + ": cannot list (" + ec.message() + ")");
  if (clouds.empty()) throw Error(folder.string() + ": no .pcd clouds in this folder");
  std::sort(clouds.begin(), clouds.end());
  return clouds;
}

}  // namespace trellis
