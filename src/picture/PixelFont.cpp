#include "trellis/picture/PixelFont.hpp"

#include <cctype>
#include <map>

namespace trellis {

namespace {

// Each glyph: 5 rows of 3 columns, '#' lit.
const std::map<char, const char*>& glyphs() {
  static const std::map<char, const char*> g = {
      {'A', ".#.#.#####.##.#"}, {'B', "##.#.###.#.###."}, {'C', ".###..#..#...##"}, {'D', "##.#.##.##.###."},
      {'E', "####..##.#..###"}, {'F', "####..##.#..#.."}, {'G', ".###..#.##.#.##"}, {'H', "#.##.#####.##.#"},
      {'I', "###.#..#..#.###"}, {'J', "..#..#..##.#.#."}, {'K', "#.##.###.#.##.#"}, {'L', "#..#..#..#..###"},
      {'M', "#.########.##.#"}, {'N', "##.#.##.##.##.#"}, {'O', ".#.#.##.##.#.#."}, {'P', "##.#.###.#..#.."},
      {'Q', ".#.#.##.##.#.##"}, {'R', "##.#.###.#.##.#"}, {'S', ".###...#...###."}, {'T', "###.#..#..#..#."},
      {'U', "#.##.##.##.####"}, {'V', "#.##.##.##.#.#."}, {'W', "#.##.########.#"}, {'X', "#.##.#.#.#.##.#"},
      {'Y', "#.##.#.#..#..#."}, {'Z', "###..#.#.#..###"}, {'0', "####.##.##.####"}, {'1', ".#.##..#..#.###"},
      {'2', "##...#.#.#..###"}, {'3', "##...#.#...###."}, {'4', "#.##.####..#..#"}, {'5', "####..##...###."},
      {'6', ".###..####.####"}, {'7', "###..#.#..#..#."}, {'8', "####.#####.####"}, {'9', "####.####..###."},
      {' ', "..............."}, {'-', "......###......"}, {'_', "............###"}, {':', "....#.....#...."},
      {'.', ".............#."}, {'/', "..#..#.#.#..#.."}, {'(', ".#.#..#..#...#."}, {')', ".#...#..#..#.#."},
      {'=', "...###...###..."}, {',', "..........#.#.."}, {'+', "....#.###.#...."}, {'?', "##...#.#.....#."},
  };
  return g;
}

}  // namespace

int textWidth(const std::string& text, int scale) { return static_cast<int>(text.size()) * 4 * scale; }

int drawText(RgbImage& image, int x, int y, const std::string& text, Rgb colour, int scale) {
  for (char c : text) {
    const auto found = glyphs().find(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
    const char* rows = (found == glyphs().end() ? glyphs().at('?') : found->second);
    for (int r = 0; r < 5; ++r)
      for (int col = 0; col < 3; ++col) {
        if (rows[r * 3 + col] != '#') continue;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx) {
            const int px = x + col * scale + dx, py = y + r * scale + dy;
            if (px >= 0 && py >= 0 && px < static_cast<int>(image.width) && py < static_cast<int>(image.height))
              image.set(static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py), colour);
          }
      }
    x += 4 * scale;
  }
  return x;
}

}  // namespace trellis
