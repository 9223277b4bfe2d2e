// The report and its pictures: PNG encoding, outcome colours, and report.html rendered by headless
// Chromium (skipped when /usr/bin/chromium is absent; CI installs the Debian package `chromium`).
#include <array>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "EvaluationTestData.hpp"
#include "trellis/segmenter/evaluation/EvaluationOutputs.hpp"
#include "trellis/segmenter/evaluation/HtmlReport.hpp"
#include "trellis/segmenter/evaluation/OutcomePictures.hpp"
#include "trellis/segmenter/evaluation/SvgCharts.hpp"

using namespace trellis;
using namespace trellis::eval;
namespace td = trellis::testdata;
namespace fs = std::filesystem;

namespace {

constexpr const char* kChromium = "/usr/bin/chromium";

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string chromiumCommand(const fs::path& work) {
  return std::string(kChromium) +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
         " --disable-component-update --disable-sync --user-data-dir=" + (work / "profile").string();
}

}  // namespace

TEST(Report, Base64MatchesKnownVectors) {
  auto b = [](const std::string& s) { return base64(std::vector<std::uint8_t>(s.begin(), s.end())); };
  EXPECT_EQ(b(""), "");
  EXPECT_EQ(b("f"), "Zg==");
  EXPECT_EQ(b("fo"), "Zm8=");
  EXPECT_EQ(b("foobar"), "Zm9vYmFy");
}

TEST(Report, PngHasSignatureAndSize) {
  RgbImage image(7, 3, {1, 2, 3});
  const std::vector<std::uint8_t> png = encodePng(image);
  ASSERT_GT(png.size(), 33u);
  const std::array<std::uint8_t, 8> signature{0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));
  EXPECT_EQ(png[19], 7);  // IHDR width, big-endian, low byte
  EXPECT_EQ(png[23], 3);  // IHDR height
}

TEST(Report, PicturesColourErrorsRed) {
  const std::vector<Eigen::Vector3f> points{{1.f, 0.f, 0.f}, {-1.f, 0.f, 0.f}, {0.f, 1.f, 0.f}, {0.f, -1.f, 0.f}};
  const std::vector<Outcome> outcomes{Outcome::kTruePositive, Outcome::kFalsePositive, Outcome::kFalseNegative,
                                      Outcome::kNoReturn};
  const RgbImage view = birdsEyeImage(points, outcomes, 100, 5.0);  // 10 px per m, origin at (50, 50)
  EXPECT_EQ(view.get(60, 50).g, outcomeColour(Outcome::kTruePositive).g);
  EXPECT_EQ(view.get(40, 50).r, outcomeColour(Outcome::kFalsePositive).r);
  EXPECT_EQ(view.get(50, 40).r, outcomeColour(Outcome::kFalseNegative).r);
  EXPECT_GT(outcomeColour(Outcome::kFalsePositive).r, outcomeColour(Outcome::kFalsePositive).g + 100);
  EXPECT_GT(outcomeColour(Outcome::kFalseNegative).r, outcomeColour(Outcome::kFalseNegative).g + 100);

  const RgbImage range = rangeImage(2, 2, outcomes, 3);
  EXPECT_EQ(range.width, 2u);
  EXPECT_EQ(range.height, 6u);
  EXPECT_EQ(range.get(1, 5).r, outcomeColour(Outcome::kNoReturn).r);
  EXPECT_EQ(range.get(1, 0).r, outcomeColour(Outcome::kFalsePositive).r);
}

TEST(Report, ChartsShowUndefinedAsNotAvailable) {
  BarChartSpec spec;
  spec.title = "t";
  spec.categories = {"a", "b"};
  spec.series = {{"s", "#000", {0.5, std::nullopt}}};
  spec.yMax = 1.0;
  const std::string svg = svgBarChart(spec);
  EXPECT_NE(svg.find("n/a"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_NE(svgHistogram("h", {}, 0, 1, 10, "F1", "#000", 1).find("<svg"), std::string::npos);
}

TEST(Report, RendersInHeadlessChromium) {
  const td::CraftedDataset d = td::writeDataset("report", 6, 64, 512);
  EvaluationConfig config;
  config.truthDir = d.truth.string();
  config.predictionDir = d.pred.string();
  const fs::path out = d.root / "out";
  writeEvaluationOutputs(evaluateDataset(config), out.string());
  const fs::path report = out / "report.html";
  ASSERT_TRUE(fs::is_regular_file(report));
  const std::string html = slurp(report);
  EXPECT_NE(html.find("<table id=\"summary\">"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("src=\"/"), std::string::npos) << "no absolute references";

  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " not installed (Debian package: chromium)";
  const fs::path work = td::freshDir("chromium");
  const fs::path shot = work / "shot.png";
  const std::string screenshot = chromiumCommand(work) + " --screenshot=" + shot.string() +
                                 " --window-size=1200,2000 file://" + report.string() + " > " +
                                 (work / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(screenshot.c_str()), 0) << slurp(work / "log.txt");
  ASSERT_TRUE(fs::is_regular_file(shot)) << slurp(work / "log.txt");
  // A blank page of this size compresses to a few kB; tables, charts and pictures take far more.
  EXPECT_GT(fs::file_size(shot), 40'000u);
  if (const char* keep = std::getenv("TRELLIS_KEEP_SCREENSHOT")) fs::copy_file(shot, keep, fs::copy_options::overwrite_existing);

  const fs::path dom = work / "dom.html";
  const std::string dump = chromiumCommand(work) + " --dump-dom file://" + report.string() + " > " + dom.string() +
                           " 2> " + (work / "log2.txt").string();
  ASSERT_EQ(std::system(dump.c_str()), 0) << slurp(work / "log2.txt");
  const std::string rendered = slurp(dom);
  EXPECT_NE(rendered.find("micro (confusion summed over all clouds)"), std::string::npos);
  EXPECT_NE(rendered.find("Sample clouds by outcome"), std::string::npos);
  EXPECT_NE(rendered.find("Trellis evaluation - hybrid"), std::string::npos);
}
