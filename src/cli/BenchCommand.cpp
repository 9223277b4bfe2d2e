// trellis bench scan: ms per scan and Mrays/s of the full sensor model, against the bare
// rtcIntersect1 loop over the same rays measured in the same run (the machine's floor).
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include <atomic>
#include <filesystem>
#include <thread>

#include <sys/resource.h>
#include <unistd.h>

#include <tbb/global_control.h>

#include "trellis/cli/BenchClock.hpp"
#include "trellis/cli/Commands.hpp"
#include "trellis/cli/Paths.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/dataset/CloudFactory.hpp"
#include "trellis/io/PcdFile.hpp"
#include "trellis/bench/RayFloor.hpp"
#include "trellis/scene/SceneFile.hpp"
#include "trellis/scene/SensorPlacement.hpp"
#include "trellis/sensor/SensorFile.hpp"

namespace trellis::cli {

namespace {

struct BenchScanArgs {
  std::vector<std::string> scenes;
  std::string sensor;
  int repeats = 60;
  int threads = 0;
};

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

struct BenchGenerateArgs {
  std::vector<std::string> scenes;
  std::string sensor;
  int count = 200;
  int threads = 2;
};

double peakMemoryMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

// clouds/s of the whole dataset path (fresh scene draw, scan, PCD, sha256, manifest) against the
// floor: the scans themselves plus PCD writing, the part no dataset tool can skip.
void benchGenerate(const std::string& path, const Scanner& scanner, int count, int threads) {
  namespace fs = std::filesystem;
  const SceneTemplate scene = loadSceneTemplate(path);
  const fs::path scratch = fs::temp_directory_path() / ("trellis-bench-generate-" + std::to_string(getpid()));
  fs::remove_all(scratch);

  DatasetOptions options;
  options.out = scratch / "full";
  options.count = static_cast<std::uint64_t>(count);
  options.workers = static_cast<std::size_t>(threads);
  CloudFactory factory(scene, scanner, {}, 1, options.workers);
  const auto start = std::chrono::steady_clock::now();
  runDataset(options, [&](std::uint64_t i, std::size_t w) { return factory.make(i, w); }, nullptr);
  const double fullSeconds = millisecondsSince(start) / 1e3;

  // The floor, over the same clouds and workers: each worker's clock runs only while it scans a
  // pre-drawn, pre-built scene and writes the PCD; scene draws, BVH builds, hashes and the
  // manifest are left out. Floor throughput = clouds / the busiest worker's clocked time.
  fs::create_directories(scratch / "floor");
  std::vector<double> busy(static_cast<std::size_t>(threads), 0.0);
  std::atomic<int> next{0};
  auto floorWorker = [&](std::size_t w) {
    for (int i = next++; i < count; i = next++) {
      const auto index = static_cast<std::uint64_t>(i);
      const DrawnScene drawn = scene.draw(1, index, false);
      const EmbreeScene embree(drawn.scene);
      const auto t0 = std::chrono::steady_clock::now();
      const Cloud cloud = scanner.scan(embree, drawn.sensorPose, 1, index);
      writeCloud((scratch / "floor" / (cloudStem(index) + ".pcd")).string(), cloud, PcdEncoding::kBinary);
      busy[w] += millisecondsSince(t0) / 1e3;
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t w = 1; w < busy.size(); ++w) workers.emplace_back(floorWorker, w);
  floorWorker(0);
  for (auto& t : workers) t.join();
  const double floorSeconds = *std::max_element(busy.begin(), busy.end());
  fs::remove_all(scratch);
  const double full = count / fullSeconds, floor = count / floorSeconds;
  std::cout << std::fixed << std::setprecision(1) << "scene " << scene.name << " (" << count << " clouds, "
            << threads << " threads" << (scene.isStatic() ? "" : ", fresh draw per cloud") << ")\n"
            << "  dataset run      : " << std::setw(7) << full << " clouds/s\n"
            << "  floor (scan+PCD) : " << std::setw(7) << floor << " clouds/s\n"
            << std::setprecision(2) << "  ratio floor/run  : " << std::setw(7) << floor / full << "  (goal <= 1.5)\n"
            << std::setprecision(0) << "  peak memory so far: " << peakMemoryMb() << " MB (goal <= 500)\n";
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

  auto gen = std::make_shared<BenchGenerateArgs>();
  gen->sensor = bundledFile("sensors/os1-128.yaml");
  gen->scenes = {bundledFile("scenes/train_parallelepipeds.yaml"), bundledFile("scenes/eval_reticular.yaml")};
  CLI::App* generate = bench->add_subcommand(
      "generate",
      "clouds/s of a whole dataset run (scene draw, scan, PCD, sha256, manifest) and of the floor "
      "(the scans plus PCD writing of the same clouds, without scene draws, BVH builds, hashes or "
      "manifest), with peak memory.\n\nExample:\n"
      "  trellis bench generate --count 200 --threads 2");
  generate->add_option("--scene", gen->scenes, "Scene YAML files (repeatable)")->capture_default_str();
  generate->add_option("--sensor", gen->sensor, "Sensor YAML or Ouster metadata JSON")->capture_default_str();
  generate->add_option("--count", gen->count, "Clouds per scene (>= 1)")->capture_default_str();
  generate->add_option("--threads", gen->threads, "Worker threads")->capture_default_str();
  generate->callback([gen] {
    if (gen->count < 1 || gen->threads < 1) throw Error("--count and --threads must be at least 1");
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(gen->threads));
    const Scanner scanner(loadSensorFile(gen->sensor));
    for (const auto& scene : gen->scenes) benchGenerate(scene, scanner, gen->count, gen->threads);
  });
}

}  // namespace trellis::cli
