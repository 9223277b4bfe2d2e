// trellis generate: the options; the run itself is in GenerateRun.cpp.
#include <memory>

#include "trellis/cli/Commands.hpp"
#include "trellis/cli/GenerateRun.hpp"
#include "trellis/cli/Paths.hpp"

namespace trellis::cli {

void addGenerateCommand(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  args->sensor = bundledFile("sensors/os1-128.yaml");
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Ray-cast a scene with a LiDAR and write a labelled dataset: OUT/clouds/NNNNNN.pcd, "
      "OUT/manifest.jsonl (files with sha256, sensor pose, scene draws, points per class) and "
      "OUT/dataset.yaml. Cloud i is a pure function of (scene, sensor, seed, i).\n\nExamples:\n"
      "  trellis generate --scene scenes/eval_reticular.yaml --count 10 --seed 1 --out out/eval\n"
      "  trellis generate --scene scenes/train_parallelepipeds.yaml --count 10000 --seed 1 --kitti "
      "--shard 0/4 --resume --out out/train-0");
  cmd->add_option("--scene", args->scene, "Scene YAML (see scenes/README.md)")->required();
  cmd->add_option("--sensor", args->sensor, "Sensor YAML (sensors/README.md) or Ouster metadata JSON")
      ->capture_default_str();
  cmd->add_option("--count", args->count, "Clouds in the dataset (1 to 1000000)")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of every random draw (scene, pose, noise, dropout)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder")->required();
  cmd->add_option("--threads", args->threads,
                  "Worker threads (0 = all cores; more than the hardware threads is clamped to them, with a "
                  "note); output is byte-identical for any value")
      ->capture_default_str();
  cmd->add_option("--frame", args->frame, "Point frame: sensor (Ouster sensor frame) or lidar; the manifest's sensor_pose maps this frame to the world")
      ->capture_default_str();
  cmd->add_option("--layout", args->layout,
                  "organized (rows = beams x columns, NaN for no return) or dense (returns only)")
      ->capture_default_str();
  cmd->add_option("--order", args->order,
                  "Column order of organized clouds: destaggered (as ouster-ros) or staggered (as fired)")
      ->capture_default_str();
  cmd->add_option("--encoding", args->encoding, "PCD data encoding: binary, binary_compressed or ascii")
      ->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "Make only shard K of N (K/N, e.g. 0/4): every N-th cloud; merge with 'trellis dataset merge'");
  cmd->add_flag("--contiguous", args->contiguous, "With --shard: contiguous index ranges instead of every N-th");
  cmd->add_flag("--resume", args->resume,
                "Finish or repair the dataset already in --out (it must be the same scene, sensor, seed and "
                "options): keep clouds whose files match their manifest record, make only what is missing or corrupt");
  cmd->add_flag("--force", args->force,
                "Empty --out first when it holds another dataset (only a folder generate made); without it, "
                "generate refuses a non-empty --out that is not this dataset");
  cmd->add_flag("--kitti", args->kitti, "Also write the SemanticKITTI layout: OUT/sequences/00/{velodyne,labels,rowcol}, poses.txt, "
                "times.txt, calib.txt and OUT/semantic-kitti*.yaml for the semantic-kitti-api");
  cmd->add_flag("--previews", args->previews, "Also write previews/*-range.png and *-bev.png coloured by class");
  cmd->callback([args] { runGenerate(*args); });
}

}  // namespace trellis::cli
