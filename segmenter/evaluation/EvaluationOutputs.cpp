#include "trellis/segmenter/evaluation/EvaluationOutputs.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include <unistd.h>

#include "trellis/core/Error.hpp"
#include "trellis/segmenter/evaluation/HtmlReport.hpp"
#include "trellis/segmenter/evaluation/OutcomePictures.hpp"
#include "trellis/segmenter/evaluation/ResultFiles.hpp"

namespace fs = std::filesystem;

namespace trellis::eval {

std::vector<OutputFile> renderEvaluationOutputs(const EvaluationResult& result) {
  PictureFiles pictures;
  for (const SampleCloud& sample : result.samples) {
    pictures[birdsEyePicturePath(sample)] = encodePng(keyedBirdsEyeImage(sample));
    if (sample.organized()) pictures[rangePicturePath(sample)] = encodePng(keyedRangeImage(sample));
    pictures[classesPicturePath(sample)] = encodePng(truthAndPredictionImage(sample));
  }
  std::vector<OutputFile> files;
  files.push_back({"per_cloud.csv", perCloudCsv(result)});
  files.push_back({"summary.json", summaryJson(result)});
  files.push_back({"report.html", htmlReport(result, pictures)});
  for (const auto& [path, png] : pictures) files.push_back({path, std::string(png.begin(), png.end())});
  return files;
}

void writeOutputFiles(const std::string& outDir, const std::vector<OutputFile>& files) {
  const std::string suffix = ".partial-" + std::to_string(::getpid());
  std::vector<fs::path> temporaries;
  const auto removeTemporaries = [&] {
    std::error_code ignored;
    for (const fs::path& t : temporaries) fs::remove(t, ignored);
  };
  try {
    for (const OutputFile& file : files) {
      const fs::path target = fs::path(outDir) / file.relativePath;
      std::error_code ec;
      fs::create_directories(target.parent_path(), ec);
      if (ec) throw Error(target.parent_path().string() + ": cannot create folder: " + ec.message());
      const fs::path temporary = target.string() + suffix;
      temporaries.push_back(temporary);
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      out.write(file.bytes.data(), static_cast<std::streamsize>(file.bytes.size()));
      out.close();
      if (!out) throw Error(target.string() + ": cannot write");
    }
    // Only once every file is complete on disk do any of them replace the previous outputs.
    for (std::size_t i = 0; i < files.size(); ++i) {
      const fs::path target = fs::path(outDir) / files[i].relativePath;
      std::error_code ec;
      fs::rename(temporaries[i], target, ec);
      if (ec) throw Error(target.string() + ": cannot move into place: " + ec.message());
    }
  } catch (...) {
    removeTemporaries();
    throw;
  }
}

void writeEvaluationOutputs(const EvaluationResult& result, const std::string& outDir) {
  const std::vector<OutputFile> files = renderEvaluationOutputs(result);
  writeOutputFiles(outDir, files);
  std::set<fs::path> written;
  for (const OutputFile& file : files) written.insert(fs::path(outDir) / file.relativePath);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(outDir) / "pictures", ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = std::regex_match(name, std::regex(R"(.+_(birdseye|range|classes)\.png)"));
    if (ours && written.count(entry.path()) == 0) fs::remove(entry.path(), ec);
  }
}

}  // namespace trellis::eval
