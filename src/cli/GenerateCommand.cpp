// trellis generate: ray-cast a scene with a sensor and write labelled PCD clouds.
#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <tbb/global_control.h>

#include "cli/Commands.hpp"
#include "cli/Paths.hpp"
#include "core/Error.hpp"
#include "io/PcdFile.hpp"
#include "raycast/Scanner.hpp"
#include "scene/SceneFile.hpp"
#include "scene/SensorPlacement.hpp"
#include "sensor/SensorFile.hpp"

namespace trellis::cli {

namespace {

struct GenerateArgs {
  std::string scene;
  std::string sensor;
  long long count = 1;
  std::uint64_t seed = 0;
  std::string out;
  int threads = 0;
  std::string frame = "sensor";
  std::string layout = "organized";
  std::string order = "destaggered";
  std::string encoding = "binary";
};

std::string cloudName(long long index) {
  std::ostringstream name;
  name << std::setw(6) << std::setfill('0') << index << ".pcd";
  return name.str();
}

// Fails early, before any cloud is made, when the output folder cannot take files.
void prepareOutputFolder(const std::filesystem::path& clouds) {
  std::error_code error;
  std::filesystem::create_directories(clouds, error);
  if (error) throw Error(clouds.string() + ": cannot create the output folder: " + error.message());
  const auto probe = clouds / ".trellis-write-test";
  std::ofstream test(probe);
  if (!test) throw Error(clouds.string() + ": the output folder is not writable");
  test.close();
  std::filesystem::remove(probe, error);
}

void writeDatasetFile(const std::filesystem::path& out, const GenerateArgs& args,
                      const SensorSpec& sensor, const Scene& scene) {
  const auto path = out / "dataset.yaml";
  const auto temporary = out / ".dataset.yaml.tmp";
  {
    std::ofstream file(temporary);
    file << "# Written by trellis generate; the label field of every cloud uses these classes.\n"
         << "tool: trellis " << TRELLIS_VERSION << "\n"
         << "scene: " << args.scene << "\n"
         << "scene_name: \"" << scene.name << "\"\n"
         << "sensor: " << args.sensor << "\n"
         << "sensor_name: \"" << sensor.name << "\"\n"
         << "seed: " << args.seed << "\n"
         << "count: " << args.count << "\n"
         << "frame: " << args.frame << "\n"
         << "layout: " << args.layout << "\n"
         << "column_order: " << args.order << "\n"
         << "classes:\n";
    for (int c = 0; c < kClassCount; ++c)
      file << "  " << c << ": " << className(static_cast<SemanticClass>(c)) << "\n";
    file << "positive_classes: [structure]\n";
    if (!file) throw Error(path.string() + ": cannot write the dataset description");
  }
  std::filesystem::rename(temporary, path);
}

template <typename Enum, std::size_t N>
Enum choose(const std::string& option, const std::string& value,
            const std::array<std::pair<const char*, Enum>, N>& choices) {
  for (const auto& [name, e] : choices)
    if (value == name) return e;
  throw Error(option + ": unknown value '" + value + "'");
}

void runGenerate(const GenerateArgs& args) {
  if (args.count < 1) throw Error("--count must be at least 1 (got " + std::to_string(args.count) + ")");
  ScanOptions options;
  options.frame = choose<PointFrame, 2>("--frame", args.frame,
                                        {{{"sensor", PointFrame::kSensor}, {"lidar", PointFrame::kLidar}}});
  options.layout = choose<CloudLayoutKind, 2>(
      "--layout", args.layout, {{{"organized", CloudLayoutKind::kOrganized}, {"dense", CloudLayoutKind::kDense}}});
  options.order = choose<ColumnOrder, 2>(
      "--order", args.order, {{{"destaggered", ColumnOrder::kDestaggered}, {"staggered", ColumnOrder::kStaggered}}});
  PcdEncoding encoding;
  if (!parsePcdEncoding(args.encoding, encoding))
    throw Error("--encoding: unknown value '" + args.encoding + "' (binary, binary_compressed, ascii)");

  // Read and check every input before touching the output folder.
  const SensorSpec sensor = loadSensorFile(args.sensor);
  const Scene scene = loadSceneFile(args.scene);
  const std::filesystem::path out(args.out);
  prepareOutputFolder(out / "clouds");

  std::unique_ptr<tbb::global_control> threads;
  if (args.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(args.threads));
  const EmbreeScene embree(scene);
  const Scanner scanner(sensor);
  writeDatasetFile(out, args, sensor, scene);

  for (long long i = 0; i < args.count; ++i) {
    const auto index = static_cast<std::uint64_t>(i);
    const Pose pose = sampleSensorPose(scene, args.seed, index);
    const Cloud cloud = scanner.scan(embree, pose, args.seed, index, options);
    const std::string path = (out / "clouds" / cloudName(i)).string();
    writeCloud(path, cloud, encoding);

    std::array<std::size_t, kClassCount> perClass{};
    std::size_t returns = 0;
    for (const auto& p : cloud.points) {
      if (!std::isfinite(p.x)) continue;
      ++returns;
      if (p.label < kClassCount) ++perClass[p.label];
    }
    std::cout << cloudName(i) << "  " << returns << " points";
    for (int c = 1; c < kClassCount; ++c)
      if (perClass[static_cast<std::size_t>(c)] > 0)
        std::cout << "  " << className(static_cast<SemanticClass>(c)) << " "
                  << perClass[static_cast<std::size_t>(c)];
    std::cout << "  -> " << path << "\n";
  }
}

}  // namespace

void addGenerateCommand(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  args->sensor = bundledFile("sensors/os1-128.yaml");
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Ray-cast a scene with a LiDAR and write labelled PCD clouds to OUT/clouds/NNNNNN.pcd.\n"
      "Cloud i is a pure function of (scene, sensor, seed, i).\n\nExample:\n"
      "  trellis generate --scene scenes/eval_reticular.yaml --count 10 --seed 1 --out out/eval");
  cmd->add_option("--scene", args->scene, "Scene YAML (see scenes/README.md)")->required();
  cmd->add_option("--sensor", args->sensor,
                  "Sensor YAML (sensors/README.md) or Ouster metadata JSON")
      ->capture_default_str();
  cmd->add_option("--count", args->count, "Number of clouds to make (>= 1)")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of every random draw (poses, noise, dropout)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder; clouds go to OUT/clouds/")->required();
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores); output is identical for any value")
      ->capture_default_str();
  cmd->add_option("--frame", args->frame, "Point frame: sensor (Ouster sensor frame) or lidar")
      ->capture_default_str();
  cmd->add_option("--layout", args->layout,
                  "organized (rows = beams x columns, NaN for no return) or dense (returns only)")
      ->capture_default_str();
  cmd->add_option("--order", args->order,
                  "Column order of organized clouds: destaggered (as ouster-ros) or staggered (as fired)")
      ->capture_default_str();
  cmd->add_option("--encoding", args->encoding, "PCD data encoding: binary, binary_compressed or ascii")
      ->capture_default_str();
  cmd->callback([args] { runGenerate(*args); });
}

}  // namespace trellis::cli
