#include "trellis/segmenter/evaluation/EvaluationOutputs.hpp"

#include <filesystem>
#include <regex>
#include <set>

#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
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
  std::vector<fs::path> madeFolders;  // removed again (when empty) if the outputs fail
  std::vector<std::string> temporaries;
  const auto undo = [&] {
    std::error_code ignored;
    for (const std::string& t : temporaries) fs::remove(t, ignored);
    for (auto it = madeFolders.rbegin(); it != madeFolders.rend(); ++it) fs::remove(*it, ignored);
  };
  try {
    for (const OutputFile& file : files) {
      const fs::path target = fs::path(outDir) / file.relativePath;
      std::error_code ec;
      // Found before anything is replaced: a folder where an output goes could only fail late.
      if (fs::is_directory(target, ec))
        throw Error(target.string() + ": is a folder; remove it or choose another --out");
      for (fs::path folder = target.parent_path(); !folder.empty() && !fs::exists(folder, ec);
           folder = folder.parent_path())
        madeFolders.insert(madeFolders.begin(), folder);
      fs::create_directories(target.parent_path(), ec);
      if (ec) throw Error(target.parent_path().string() + ": cannot create folder: " + ec.message());
      temporaries.push_back(writeTemporaryFile(target.string(), file.bytes.data(), file.bytes.size()));
    }
    // Only once every file is complete on disk do any of them replace the previous outputs.
    for (std::size_t i = 0; i < files.size(); ++i)
      moveIntoPlace(temporaries[i], (fs::path(outDir) / files[i].relativePath).string());
  } catch (...) {
    undo();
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
