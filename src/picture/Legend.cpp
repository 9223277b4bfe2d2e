#include "trellis/picture/Legend.hpp"

#include <algorithm>

#include "trellis/picture/PixelFont.hpp"

namespace trellis {

namespace {
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kSwatchEdge{30, 30, 30};
constexpr int kRowHeight = 16;
constexpr int kSwatchWidth = 18;

void drawSwatch(RgbImage& image, int x, int top, Rgb colour) {
  fillRect(image, x, top, x + kSwatchWidth, top + 10, kSwatchEdge);
  fillRect(image, x + 1, top + 1, x + kSwatchWidth - 1, top + 9, colour);
}
}  // namespace

void fillRect(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  for (int y = std::max(0, y0); y < std::min<int>(y1, static_cast<int>(image.height)); ++y)
    for (int x = std::max(0, x0); x < std::min<int>(x1, static_cast<int>(image.width)); ++x)
      image.set(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), colour);
}

void drawLegend(RgbImage& image, int x, int y, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  int wide = 0;
  for (const auto& e : entries) wide = std::max(wide, textWidth(e.text));
  fillRect(image, x, y, x + wide + 40, y + kRowHeight * static_cast<int>(entries.size()) + 8, {250, 250, 250});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int top = y + 6 + static_cast<int>(i) * kRowHeight;
    drawSwatch(image, x + 6, top, entries[i].colour);
    drawText(image, x + 30, top, entries[i].text, kInk);
  }
}

RgbImage withCaption(const RgbImage& picture, const std::vector<LegendEntry>& entries, const std::string& note) {
  const int width = static_cast<int>(picture.width);
  // Lay the entries out first, to know how many rows the strip needs.
  std::vector<std::pair<int, int>> at;  // x, row of each entry
  int x = 6, row = 0;
  for (const auto& e : entries) {
    const int wide = kSwatchWidth + 6 + textWidth(e.text) + 14;
    if (x > 6 && x + wide > width) x = 6, ++row;
    at.emplace_back(x, row);
    x += wide;
  }
  const int rows = (entries.empty() ? 0 : row + 1) + (note.empty() ? 0 : 1);
  RgbImage out(picture.width, picture.height + static_cast<std::uint32_t>(rows * kRowHeight + 6), {255, 255, 255});
  std::copy(picture.pixels.begin(), picture.pixels.end(), out.pixels.begin());
  const int top = static_cast<int>(picture.height) + 6;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y = top + at[i].second * kRowHeight;
    drawSwatch(out, at[i].first, y, entries[i].colour);
    drawText(out, at[i].first + kSwatchWidth + 6, y, entries[i].text, kInk);
  }
  if (!note.empty()) drawText(out, 6, top + (rows - 1) * kRowHeight, note, kInk);
  return out;
}

}  // namespace trellis
