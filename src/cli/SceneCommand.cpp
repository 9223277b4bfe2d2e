// trellis validate / trellis scene export / trellis scene bench: look at a scene file without
// generating clouds.
#include <algorithm>
#include <array>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/BenchClock.hpp"
#include "cli/Commands.hpp"
#include "core/Error.hpp"
#include "raycast/EmbreeScene.hpp"
#include "scene/SceneExport.hpp"
#include "scene/SceneFile.hpp"

namespace trellis::cli {

namespace {

struct SceneArgs {
  std::string scene;
  std::uint64_t seed = 0;
  std::uint64_t cloud = 0;
  int draws = 20;
  int repeats = 50;
  std::string out;
  bool values = false;
  double x = 0, y = 0;
};

void printSummary(const std::string& path, const SceneTemplate& t, const DrawnScene& d) {
  std::array<std::size_t, kClassCount> perClass{};
  for (const auto& mesh : d.scene.worldMeshes())
    perClass[std::min<std::size_t>(static_cast<std::uint32_t>(mesh.surface.semantic), kClassCount - 1)] +=
        mesh.triangles.size();
  std::cout << path << ": ok - scene '" << t.name << "', " << t.objects.size() << " objects, "
            << (t.isStatic() ? "fixed" : "drawn afresh per cloud") << "; " << d.scene.triangleCount()
            << " triangles (" << d.scene.placed.size() << " shared-mesh placements), " << d.scene.solids.size()
            << " solids, " << d.scene.members.size() << " members";
  for (int c = 1; c < kClassCount; ++c)
    if (perClass[static_cast<std::size_t>(c)] > 0)
      std::cout << ", " << className(static_cast<SemanticClass>(c)) << " " << perClass[static_cast<std::size_t>(c)];
  const Vec3 p = d.sensorPose.translation();
  std::cout << "; sensor at [" << std::fixed << std::setprecision(2) << p.x() << ", " << p.y() << ", " << p.z()
            << "]\n";
}

void runValidate(const SceneArgs& args) {
  const SceneTemplate t = loadSceneTemplate(args.scene);
  // Several draws, so a range that only sometimes leaves no room for the sensor shows up here.
  DrawnScene first;
  for (int i = 0; i < std::max(1, args.draws); ++i) {
    DrawnScene d = t.draw(args.seed, static_cast<std::uint64_t>(i), false);
    if (i == 0) first = std::move(d);
  }
  printSummary(args.scene, t, first);
}

void runExport(const SceneArgs& args) {
  const SceneTemplate t = loadSceneTemplate(args.scene);
  const DrawnScene d = t.draw(args.seed, args.cloud, true);
  writeScenePly(args.out, d.scene);
  printSummary(args.scene, t, d);
  std::cout << "wrote " << args.out << " (faces carry label, instance, part)\n";
  if (args.values) std::cout << formatDrawnValues(d.values);
}

void runGroundHeight(const SceneArgs& args) {
  const SceneTemplate t = loadSceneTemplate(args.scene);
  const DrawnScene d = t.draw(args.seed, args.cloud, false, false);
  if (!d.scene.groundHeight) throw Error(args.scene + ": the scene has no 'ground' to ask the height of");
  std::cout << std::setprecision(4) << std::fixed << d.scene.surfaceAt(args.x, args.y) << "\n";
}

void runBench(const SceneArgs& args) {
  if (args.repeats < 1) throw Error("--repeats must be at least 1");
  auto start = std::chrono::steady_clock::now();
  const SceneTemplate t = loadSceneTemplate(args.scene);
  const double loadMs = millisecondsSince(start);
  DrawnScene d = t.draw(args.seed, 0, false);
  EmbreeScene embree(d.scene);
  std::vector<double> drawMs, commitMs, freshMs, rebuildMs;
  for (int i = 1; i <= args.repeats; ++i) {
    start = std::chrono::steady_clock::now();
    d = t.draw(args.seed, static_cast<std::uint64_t>(i), false);
    const double drawn = millisecondsSince(start);
    const auto commitStart = std::chrono::steady_clock::now();
    embree.update(d.scene);
    commitMs.push_back(millisecondsSince(commitStart));
    drawMs.push_back(drawn);
    freshMs.push_back(millisecondsSince(start));
  }
  // A full rebuild: read the file (building every shared mesh), draw, build every BVH anew.
  for (int i = 0; i < std::min(args.repeats, 10); ++i) {
    start = std::chrono::steady_clock::now();
    const SceneTemplate again = loadSceneTemplate(args.scene);
    const DrawnScene fresh = again.draw(args.seed, static_cast<std::uint64_t>(i), false);
    const EmbreeScene rebuilt(fresh.scene);
    rebuildMs.push_back(millisecondsSince(start));
  }
  std::cout << std::fixed << std::setprecision(2) << "scene " << t.name << ": " << d.scene.triangleCount()
            << " triangles, " << d.scene.placed.size() << " shared-mesh placements, " << d.scene.meshes.size()
            << " per-draw meshes; first load " << loadMs << " ms\n"
            << "  fresh draw (randomize + commit): " << std::setw(8) << median(freshMs) << " ms median of "
            << freshMs.size() << "  (randomize " << median(drawMs) << " ms, Embree update+commit "
            << median(commitMs) << " ms; goal <= 5 ms)\n"
            << "  full rebuild (load + draw + BVH): " << std::setw(8) << median(rebuildMs) << " ms median of "
            << rebuildMs.size() << "\n";
}

}  // namespace

void addSceneCommands(CLI::App& app) {
  auto args = std::make_shared<SceneArgs>();
  CLI::App* validate = app.add_subcommand(
      "validate",
      "Check a scene file without generating: reads it, draws --draws clouds' scenes and places the sensor in "
      "each, prints a summary. Problems are one line FILE:LINE: what is wrong.\n\nExample:\n"
      "  trellis validate scenes/truss_crossed.yaml");
  validate->add_option("FILE", args->scene, "Scene YAML (scenes/README.md)")->required();
  validate->add_option("--seed", args->seed, "Seed of the draws")->capture_default_str();
  validate->add_option("--draws", args->draws, "How many clouds' scenes to draw")->capture_default_str();
  validate->callback([args] { runValidate(*args); });

  CLI::App* scene = app.add_subcommand("scene", "Scene tools: export a drawn scene as a labelled mesh, ask the ground height, bench draws.");
  scene->require_subcommand(1);
  CLI::App* exporter = scene->add_subcommand(
      "export",
      "Write the scene of cloud --cloud at --seed as a binary PLY mesh whose faces carry label (class), "
      "instance and part, for CloudCompare or Blender.\n\nExample:\n"
      "  trellis scene export scenes/train_parallelepipeds.yaml --seed 1 --out scene.ply");
  exporter->add_option("FILE", args->scene, "Scene YAML")->required();
  exporter->add_option("--seed", args->seed, "Seed, as given to trellis generate")->capture_default_str();
  exporter->add_option("--cloud", args->cloud, "Cloud index whose scene to draw")->capture_default_str();
  exporter->add_option("--out", args->out, "Output .ply file")->required();
  exporter->add_flag("--values", args->values, "Also print every value the draw picked");
  exporter->callback([args] { runExport(*args); });

  CLI::App* height = scene->add_subcommand(
      "ground-height",
      "Print the ground height (m) under (X, Y) in the scene of cloud --cloud at --seed: the height objects "
      "with on_ground, trees and above_ground sensors stand on.\n\nExample:\n"
      "  trellis scene ground-height scenes/pylon.yaml 3 3 --seed 1 --cloud 0");
  height->add_option("FILE", args->scene, "Scene YAML")->required();
  height->add_option("X", args->x, "x (m)")->required();
  height->add_option("Y", args->y, "y (m)")->required();
  height->add_option("--seed", args->seed, "Seed, as given to trellis generate")->capture_default_str();
  height->add_option("--cloud", args->cloud, "Cloud index whose scene to draw")->capture_default_str();
  height->callback([args] { runGroundHeight(*args); });

  CLI::App* bench = scene->add_subcommand(
      "bench",
      "Median cost of a fresh draw (randomize + Embree commit, shared meshes kept) and of a full rebuild.\n\n"
      "Example:\n  trellis scene bench scenes/train_parallelepipeds.yaml --repeats 100");
  bench->add_option("FILE", args->scene, "Scene YAML")->required();
  bench->add_option("--seed", args->seed, "Seed of the draws")->capture_default_str();
  bench->add_option("--repeats", args->repeats, "Fresh draws to time (>= 1)")->capture_default_str();
  bench->callback([args] { runBench(*args); });
}

}  // namespace trellis::cli
