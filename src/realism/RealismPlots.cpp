#include "trellis/realism/RealismPlots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "trellis/picture/RgbImage.hpp"
#include "trellis/picture/PixelFont.hpp"

namespace trellis {

namespace {

const Rgb kInk{40, 40, 40};
const Rgb kGrid{225, 225, 225};
const Rgb kWhite{255, 255, 255};
const Rgb kSetColours[] = {{200, 40, 40}, {30, 90, 200}, {30, 150, 60}, {200, 130, 0}, {130, 60, 170}, {0, 150, 160}};

struct Series {
  std::string name;
  std::vector<double> y;  // NaN: no value at this x
};

struct Panel {
  std::string title;
  std::vector<std::string> xLabels;  // one per x; "" leaves an x unlabelled
  std::vector<Series> series;
};

void line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  const int steps = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  for (int k = 0; k <= steps; ++k) {
    const int x = steps ? x0 + (x1 - x0) * k / steps : x0;
    const int y = steps ? y0 + (y1 - y0) * k / steps : y0;
    for (int d = 0; d < 2; ++d)
      if (x >= 0 && y + d >= 0 && x < static_cast<int>(image.width) && y + d < static_cast<int>(image.height))
        image.set(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y + d), colour);
  }
}

std::string tick(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Draws `panel` in the box (left, top, width, height) of `image`; the y axis spans 0..max.
void drawPanel(RgbImage& image, int left, int top, int width, int height, const Panel& panel) {
  drawText(image, left + 50, top + 4, panel.title, kInk);
  const int plotLeft = left + 50, plotTop = top + 20, plotWidth = width - 70, plotHeight = height - 60;
  double maxY = 0;
  for (const Series& s : panel.series)
    for (double y : s.y)
      if (std::isfinite(y)) maxY = std::max(maxY, y);
  if (!(maxY > 0)) maxY = 1;
  maxY *= 1.05;
  for (int k = 0; k <= 4; ++k) {
    const int y = plotTop + plotHeight - plotHeight * k / 4;
    line(image, plotLeft, y, plotLeft + plotWidth, y, kGrid);
    drawText(image, left + 2, y - 5, tick(maxY * k / 4), kInk);
  }
  line(image, plotLeft, plotTop, plotLeft, plotTop + plotHeight, kInk);
  const std::size_t count = panel.xLabels.size();
  auto xAt = [&](std::size_t i) {
    return plotLeft + (count > 1 ? static_cast<int>(plotWidth * static_cast<double>(i) / static_cast<double>(count - 1)) : plotWidth / 2);
  };
  auto yAt = [&](double v) { return plotTop + plotHeight - static_cast<int>(plotHeight * v / maxY); };
  for (std::size_t i = 0; i < count; ++i)
    if (!panel.xLabels[i].empty())
      drawText(image, xAt(i) - textWidth(panel.xLabels[i]) / 2, plotTop + plotHeight + 8, panel.xLabels[i], kInk);
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const Rgb colour = kSetColours[s % std::size(kSetColours)];
    const std::vector<double>& y = panel.series[s].y;
    for (std::size_t i = 0; i < y.size() && i < count; ++i) {
      if (!std::isfinite(y[i])) continue;
      for (int dx = -2; dx <= 2; ++dx) line(image, xAt(i) + dx, yAt(y[i]) - 2, xAt(i) + dx, yAt(y[i]) + 1, colour);
      if (i + 1 < y.size() && i + 1 < count && std::isfinite(y[i + 1]))
        line(image, xAt(i), yAt(y[i]), xAt(i + 1), yAt(y[i + 1]), colour);
    }
    const int legendY = plotTop + plotHeight + 26;
    const int legendX = plotLeft + static_cast<int>(s) * (plotWidth / static_cast<int>(std::max<std::size_t>(1, panel.series.size())));
    line(image, legendX, legendY + 4, legendX + 16, legendY + 4, colour);
    drawText(image, legendX + 22, legendY, panel.series[s].name, colour);
  }
}

// Panels side by side, `perRow` to a row, each 480 x 300 pixels.
std::vector<std::uint8_t> panelsPng(const std::vector<Panel>& panels, int perRow) {
  const int columns = std::min<int>(perRow, static_cast<int>(panels.size()));
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  RgbImage image(static_cast<std::uint32_t>(480 * columns), static_cast<std::uint32_t>(300 * rows), kWhite);
  for (std::size_t i = 0; i < panels.size(); ++i)
    drawPanel(image, 480 * (static_cast<int>(i) % columns), 300 * (static_cast<int>(i) / columns), 480, 300, panels[i]);
  return encodePng(image);
}

}  // namespace

std::vector<RealismPlot> realismPlots(const std::vector<std::string>& names, const std::vector<RealismStats>& stats,
                                      const RealismOptions& o) {
  const std::vector<std::string> bands = rangeBandNames(o);
  auto seriesOf = [&](auto&& values) {
    std::vector<Series> series;
    for (std::size_t s = 0; s < stats.size(); ++s) series.push_back({names[s], values(stats[s])});
    return series;
  };
  std::vector<RealismPlot> plots;

  Panel rows{"RETURN FRACTION PER ROW BAND (TOP FIRST)", {}, {}};
  for (int b = 0; b < o.rowBands; ++b) rows.xLabels.push_back(std::to_string(b + 1));
  rows.series = seriesOf([](const RealismStats& s) { return s.returnFractionByRowBand; });
  Panel share{"SHARE OF RETURNS PER RANGE BAND", bands, seriesOf([](const RealismStats& s) { return s.returnShareByRangeBand; })};
  Panel noise{"RANGE NOISE SIGMA (MM) FROM PLANE FITS", bands,
              seriesOf([](const RealismStats& s) { return s.planeNoiseMmByRangeBand; })};
  plots.push_back({"returns-and-noise", panelsPng({rows, share, noise}, 3)});

  auto histogramPanels = [&](const char* what, auto&& histogramOf, auto&& upperOf) {
    std::vector<Panel> panels;
    for (std::size_t b = 0; b < bands.size(); ++b) {
      Panel panel{std::string(what) + ", " + bands[b], {}, {}};
      for (int k = 0; k < o.histogramBins; ++k)
        panel.xLabels.push_back(k == 0 ? "0" : k == o.histogramBins - 1 ? upperOf() : "");
      for (std::size_t s = 0; s < stats.size(); ++s) panel.series.push_back({names[s], histogramOf(stats[s])[b]});
      panels.push_back(panel);
    }
    return panelsPng(panels, 3);
  };
  bool anyReflectivity = false, anyNearIr = false;
  for (const RealismStats& s : stats) anyReflectivity |= s.hasReflectivity, anyNearIr |= s.hasNearIr;
  if (anyReflectivity)
    plots.push_back({"reflectivity", histogramPanels(
                                         "REFLECTIVITY", [](const RealismStats& s) { return s.reflectivityHistogram; },
                                         [] { return std::string("255"); })});
  if (anyNearIr)
    plots.push_back({"near-ir", histogramPanels(
                                    "NEAR-IR / OWN P99", [](const RealismStats& s) { return s.nearIrHistogram; },
                                    [] { return std::string("P99"); })});
  return plots;
}

}  // namespace trellis
