// trellis bench scan: ms per scan and Mrays/s of the full sensor model, against the bare
// rtcIntersect1 loop over the same rays measured in the same run (the machine's floor).
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include <tbb/global_control.h>

#include "cli/Commands.hpp"
#include "cli/Paths.hpp"
#include "core/Error.hpp"
#include "raycast/RayFloor.hpp"
#include "scene/SceneFile.hpp"
#include "scene/SensorPlacement.hpp"
#include "sensor/SensorFile.hpp"

namespace trellis::cli {

namespace {

struct BenchScanArgs {
  std::vector<std::string> scenes;
  std::string sensor;
  int repeats = 60;
  int threads = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void benchScene(const std::string& path, const Scanner& scanner, int repeats) {
  auto start = std::chrono::steady_clock::now();
  const Scene scene = loadSceneFile(path);
  const double loadMs = millisecondsSince(start);
  start = std::chrono::steady_clock::now();
  const EmbreeScene embree(scene);
  const double buildMs = millisecondsSince(start);

  std::vector<double> full, floor;
  std::size_t checksum = 0;
  // Interleave the two so that load from other processes hits both alike; the first round of
  // each warms caches and is not counted.
  for (int i = -1; i < repeats; ++i) {
    const auto index = static_cast<std::uint64_t>(std::max(i, 0));
    const Pose pose = sampleSensorPose(scene, 1, index);
    start = std::chrono::steady_clock::now();
    const Cloud cloud = scanner.scan(embree, pose, 1, index);
    const double fullMs = millisecondsSince(start);
    RayBatch rays = scanRays(scanner, pose);
    start = std::chrono::steady_clock::now();
    checksum += traceRays(embree, rays);
    const double floorMs = millisecondsSince(start);
    checksum += cloud.size();
    if (i < 0) continue;
    full.push_back(fullMs);
    floor.push_back(floorMs);
  }
  const double rays = static_cast<double>(scanner.beams().rows()) * scanner.beams().columns();
  const double fullMedian = median(full), floorMedian = median(floor);
  std::cout << std::fixed << std::setprecision(2) << "scene " << scene.name << ": "
            << scene.triangleCount() << " triangles, load " << loadMs << " ms, BVH build "
            << buildMs << " ms\n"
            << "  full sensor model : " << std::setw(7) << fullMedian << " ms/scan  "
            << std::setw(6) << rays / fullMedian / 1e3 << " Mrays/s  (median of " << repeats << ")\n"
            << "  floor rtcIntersect1: " << std::setw(7) << floorMedian << " ms/scan  "
            << std::setw(6) << rays / floorMedian / 1e3 << " Mrays/s\n"
            << "  ratio full/floor   : " << std::setw(7) << fullMedian / floorMedian << "  (goal <= 1.30)"
            << (checksum == 0 ? " [no hits]" : "") << "\n";
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print the figures the README quotes.");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchScanArgs>();
  args->sensor = bundledFile("sensors/os1-128.yaml");
  args->scenes = {bundledFile("scenes/terrain_reticular.yaml"), bundledFile("scenes/eval_reticular.yaml")};
  CLI::App* scan = bench->add_subcommand(
      "scan",
      "ms per scan and Mrays/s of the full sensor model and of the bare rtcIntersect1 loop over the "
      "same rays (the floor), medians over --repeats scans.\n\nExample:\n  trellis bench scan "
      "--scene scenes/eval_reticular.yaml --repeats 100 --threads 1");
  scan->add_option("--scene", args->scenes, "Scene YAML files (repeatable)")->capture_default_str();
  scan->add_option("--sensor", args->sensor, "Sensor YAML or Ouster metadata JSON")->capture_default_str();
  scan->add_option("--repeats", args->repeats, "Scans per scene (>= 1)")->capture_default_str();
  scan->add_option("--threads", args->threads, "Worker threads (0 = all cores)")->capture_default_str();
  scan->callback([args] {
    if (args->repeats < 1) throw Error("--repeats must be at least 1");
    std::unique_ptr<tbb::global_control> threads;
    if (args->threads > 0)
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      static_cast<std::size_t>(args->threads));
    const Scanner scanner(loadSensorFile(args->sensor));
    std::cout << "sensor " << scanner.spec().name << ": " << scanner.beams().rows() << " x "
              << scanner.beams().columns() << " rays per scan, threads "
              << (args->threads > 0 ? std::to_string(args->threads) : std::string("all")) << "\n";
    for (const auto& scene : args->scenes) benchScene(scene, scanner, args->repeats);
  });
}

}  // namespace trellis::cli
