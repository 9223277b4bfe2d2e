#include "trellis/segmenter/evaluation/Evaluation.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <map>

#include <tbb/parallel_for.h>

#include "trellis/core/Error.hpp"
#include "trellis/io/CloudReader.hpp"
#include "trellis/io/Manifest.hpp"

namespace trellis::eval {

namespace {

struct ClassifiedCloud {
  LabelledCloud truth;
  std::vector<Outcome> outcomes;
};

// Each cloud's pose by name ("000042"), from TRUTH/manifest.jsonl when the truth is a Trellis
// dataset; empty otherwise.
std::map<std::string, Pose> manifestPoses(const std::string& truthDir) {
  std::map<std::string, Pose> poses;
  const std::filesystem::path path = std::filesystem::path(truthDir) / kManifestFile;
  if (!std::filesystem::is_regular_file(path)) return poses;
  for (const CloudRecord& record : readManifest(path.string()))
    if (!record.files.empty()) poses[std::filesystem::path(record.files.front().first).stem().string()] = record.sensorPose;
  return poses;
}

ClassifiedCloud readAndClassify(const CloudPair& pair, const PositiveClasses& positive) {
  ClassifiedCloud result;
  result.truth = readLabelledCloud(pair.truthPath);
  if (result.truth.points.empty())
    throw Error(pair.truthPath + ": truth cloud has no points, nothing to score");
  if (result.truth.classes.empty()) {
    throw Error(pair.truthPath + ": truth cloud has no label field (only x y z), nothing to score");
  }
  const PredictedLabels predicted = readPredictionCloud(pair.predictionPath);
  const std::size_t truthCount = result.truth.points.size();
  if (predicted.structure.size() != truthCount) {
    throw Error(pair.predictionPath + ": prediction has " + std::to_string(predicted.structure.size()) +
                " points but truth " + pair.truthPath + " has " + std::to_string(truthCount));
  }
  // An unorganized prediction in the same order is acceptable; a differently shaped organized one
  // means the pixels do not line up.
  if (predicted.height > 1 && result.truth.height > 1 &&
      (predicted.width != result.truth.width || predicted.height != result.truth.height)) {
    throw Error(pair.predictionPath + ": prediction is " + std::to_string(predicted.width) + " x " +
                std::to_string(predicted.height) + " but truth " + pair.truthPath + " is " +
                std::to_string(result.truth.width) + " x " + std::to_string(result.truth.height));
  }
  try {
    result.outcomes = classifyPoints(result.truth.points, result.truth.classes, predicted.structure, positive);
  } catch (const Error& e) {
    throw Error(pair.truthPath + ": " + e.what());
  }
  return result;
}

std::vector<StageTiming> stageTimings(const std::vector<StageTimes>& perCloud,
                                      const std::vector<std::string>& stages) {
  std::vector<StageTiming> out;
  std::vector<std::string> order{"total"};
  order.insert(order.end(), stages.begin(), stages.end());
  for (const std::string& stage : order) {
    std::vector<double> values;
    for (const StageTimes& times : perCloud) {
      const auto it = times.find(stage);
      if (it != times.end()) values.push_back(it->second);
    }
    if (!values.empty()) out.push_back({stage, timingStats(values)});
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::size_t, std::string>> pickSampleClouds(const std::vector<CloudScore>& clouds,
                                                                  std::size_t max) {
  std::vector<std::pair<double, std::size_t>> byF1;
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    if (const Figure f1 = clouds[i].metrics().f1) byF1.emplace_back(*f1, i);
  }
  std::vector<std::pair<std::size_t, std::string>> picks;
  if (byF1.empty()) {
    if (!clouds.empty() && max > 0) picks.emplace_back(0, "first cloud (no cloud has a defined F1)");
    return picks;
  }
  // Stable by F1 then file order, so the same data always yields the same pictures.
  std::sort(byF1.begin(), byF1.end());
  const std::pair<std::size_t, const char*> wanted[] = {
      {0, "worst F1"}, {(byF1.size() - 1) / 2, "median F1"}, {byF1.size() - 1, "best F1"}};
  for (const auto& [rank, why] : wanted) {
    if (picks.size() >= max) break;
    const std::size_t index = byF1[rank].second;
    const bool seen = std::any_of(picks.begin(), picks.end(), [&](const auto& p) { return p.first == index; });
    if (!seen) picks.emplace_back(index, why);
  }
  return picks;
}

EvaluationResult summarize(EvaluationConfig config, std::vector<CloudScore> clouds, SegmenterRun segmenter) {
  EvaluationResult result;
  result.config = std::move(config);
  result.clouds = std::move(clouds);
  result.segmenter = std::move(segmenter);
  result.totals = sumOver(result.clouds);
  result.macro = macroAverage(result.clouds);
  result.cloudTimings.resize(result.clouds.size());
  if (result.segmenter.timings) {
    const Timings& timings = *result.segmenter.timings;
    for (std::size_t i = 0; i < result.clouds.size(); ++i) {
      const auto it = timings.byCloud.find(result.clouds[i].name);
      if (it != timings.byCloud.end()) result.cloudTimings[i] = it->second;
      if (result.cloudTimings[i].count("total") == 0) ++result.cloudsWithoutTiming;
    }
    result.timing = stageTimings(result.cloudTimings, timings.stages);
  }
  return result;
}

EvaluationResult evaluateDataset(const EvaluationConfig& requested) {
  if (!(requested.rangeBandWidth > 0.0)) throw Error("range band width must be positive");
  EvaluationConfig config = requested;
  if (config.positiveSource == "default") {
    // A dataset knows its own binary task (a training set counts parallelepipeds as structure).
    std::string source;
    if (const auto fromDataset = readDatasetPositiveClasses(config.truthDir, source)) {
      config.positive = *fromDataset;
      config.positiveSource = source;
    }
  }
  std::string truthManifest;
  const std::vector<CloudPair> pairs = matchClouds(config.truthDir, config.predictionDir, truthManifest);
  SegmenterRun segmenter = readSegmenterRun(config.predictionDir);

  std::vector<CloudScore> scores(pairs.size());
  std::vector<std::string> failures(pairs.size());
  tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t i) {
    try {
      const ClassifiedCloud cloud = readAndClassify(pairs[i], config.positive);
      scores[i] = scoreCloud(pairs[i].name, cloud.truth.points, cloud.truth.classes, cloud.outcomes,
                             config.rangeBandWidth);
    } catch (const std::exception& e) {
      failures[i] = e.what();
    }
  });
  for (const std::string& failure : failures) {
    if (!failure.empty()) throw Error(failure);
  }

  EvaluationResult result = summarize(config, std::move(scores), std::move(segmenter));
  result.truthManifest = truthManifest;
  // Pictures need every point, so the few sample clouds are read a second time rather than
  // holding the whole dataset in memory.
  const std::map<std::string, Pose> poses = manifestPoses(config.truthDir);
  for (const auto& [index, why] : pickSampleClouds(result.clouds, config.maxSampleClouds)) {
    ClassifiedCloud cloud = readAndClassify(pairs[index], config.positive);
    SampleCloud sample;
    sample.name = result.clouds[index].name;
    sample.why = why;
    sample.f1 = result.clouds[index].metrics().f1;
    sample.width = cloud.truth.width;
    sample.height = cloud.truth.height;
    sample.points = std::move(cloud.truth.points);
    sample.outcomes = std::move(cloud.outcomes);
    sample.truthClasses = std::move(cloud.truth.classes);
    if (const auto pose = poses.find(sample.name); pose != poses.end()) {
      sample.worldRotation = pose->second.linear();
      sample.worldAxes = true;
    }
    result.samples.push_back(std::move(sample));
  }
  return result;
}

}  // namespace trellis::eval
