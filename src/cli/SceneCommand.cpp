// trellis validate / trellis scene export / trellis scene bench: look at a scene file without
// generating clouds.
#include <algorithm>
#include <array>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include "trellis/cli/BenchClock.hpp"
#include "trellis/cli/Commands.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/raycast/EmbreeScene.hpp"
#include "trellis/render/SceneRender.hpp"
#include "trellis/scene/SceneExport.hpp"
#include "trellis/scene/SceneFile.hpp"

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
  std::string colour = "class";
  std::string camera;  // "ex,ey,ez,tx,ty,tz"; empty: framed on the objects
  double fovDeg = 45;
  std::string size = "960x720";
  bool noSensor = false;
  bool noLegend = false;
};

std::vector<double> numbersOf(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    try {
      std::size_t used = 0;
      const std::string item = text.substr(at, comma - at);
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw Error(option + " must be numbers separated by commas, e.g. " +
                  (option == "--camera" ? std::string("12,-16,9,0,0,3") : std::string("960x720")));
    }
    at = comma + 1;
  }
  return out;
}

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

void runRender(const SceneArgs& args) {
  RenderOptions options;
  if (args.colour == "class") options.colour = RenderColour::kClass;
  else if (args.colour == "instance") options.colour = RenderColour::kInstance;
  else if (args.colour == "part") options.colour = RenderColour::kPart;
  else throw Error("--color must be class, instance or part, not '" + args.colour + "'");
  const std::size_t x = args.size.find('x');
  std::vector<double> size;
  if (x != std::string::npos) size = numbersOf(args.size.substr(0, x) + "," + args.size.substr(x + 1), "--size");
  if (size.size() != 2 || size[0] < 16 || size[1] < 16 || size[0] > 8192 || size[1] > 8192)
    throw Error("--size must be WIDTHxHEIGHT, 16..8192 pixels each, e.g. 960x720");
  const SceneTemplate t = loadSceneTemplate(args.scene);
  const DrawnScene d = t.draw(args.seed, args.cloud, false, !args.noSensor);
  const auto width = static_cast<std::uint32_t>(size[0]), height = static_cast<std::uint32_t>(size[1]);
  options.camera = frameObjects(d.scene, width, height);
  options.camera.fovDeg = args.fovDeg;
  if (!(args.fovDeg > 1 && args.fovDeg < 170)) throw Error("--fov must be within 1..170 degrees");
  if (!args.camera.empty()) {
    const std::vector<double> v = numbersOf(args.camera, "--camera");
    if (v.size() != 6) throw Error("--camera must be six numbers EX,EY,EZ,TX,TY,TZ: the eye and the point looked at");
    options.camera.eye = Vec3(v[0], v[1], v[2]);
    options.camera.target = Vec3(v[3], v[4], v[5]);
    if ((options.camera.target - options.camera.eye).norm() < 1e-9) throw Error("--camera: the eye and the target must differ");
    // Looking straight down or up: keep +y up on screen.
    if ((options.camera.target - options.camera.eye).normalized().cross(Vec3::UnitZ()).norm() < 1e-6)
      options.camera.up = Vec3::UnitY();
  }
  if (!args.noSensor) options.sensor = &d.sensorPose;
  options.legend = !args.noLegend;
  const EmbreeScene embree(d.scene);
  const std::vector<std::uint8_t> png = encodePng(renderScene(embree, options));
  writeFileAtomically(args.out, png.data(), png.size());
  const Vec3& e = options.camera.eye;
  const Vec3& c = options.camera.target;
  std::cout << "wrote " << args.out << " (" << width << "x" << height << ", coloured by " << args.colour
            << ", camera " << std::setprecision(2) << std::fixed << e.x() << "," << e.y() << "," << e.z() << ","
            << c.x() << "," << c.y() << "," << c.z() << ")\n";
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

  CLI::App* scene = app.add_subcommand("scene", "Scene tools: export a drawn scene as a labelled mesh, render it as a picture, ask the ground height, bench draws.");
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

  CLI::App* render = scene->add_subcommand(
      "render",
      "Write a PNG of the scene of cloud --cloud at --seed: a perspective camera ray cast through the same Embree "
      "scene the scanner sees, coloured by class, instance or part, the sensor pose marked (x red, y green, z blue), "
      "with a legend. Without --camera the view frames every object but the ground.\n\nExample:\n"
      "  trellis scene render scenes/pylon.yaml --seed 1 --color part --out pylon.png\n"
      "  trellis scene render scenes/pylon.yaml --camera 30,-30,20,0,0,10 --fov 40 --out pylon.png");
  render->add_option("FILE", args->scene, "Scene YAML")->required();
  render->add_option("--out", args->out, "Output .png file")->required();
  render->add_option("--seed", args->seed, "Seed, as given to trellis generate")->capture_default_str();
  render->add_option("--cloud", args->cloud, "Cloud index whose scene to draw")->capture_default_str();
  render->add_option("--color", args->colour, "class, instance or part")->capture_default_str();
  render->add_option("--camera", args->camera, "EX,EY,EZ,TX,TY,TZ: the eye and the point it looks at (m)");
  render->add_option("--fov", args->fovDeg, "Vertical field of view (degrees)")->capture_default_str();
  render->add_option("--size", args->size, "WIDTHxHEIGHT in pixels")->capture_default_str();
  render->add_flag("--no-sensor", args->noSensor, "Leave the sensor out (no placement, no marker)");
  render->add_flag("--no-legend", args->noLegend, "Leave the legend out");
  render->callback([args] { runRender(*args); });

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
