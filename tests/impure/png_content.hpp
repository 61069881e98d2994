// What a figure PNG shows, for the figures tests: decode (stb_image), find the
// plot frames (black axis boxes of PLplot panels, light frames of the
// renderer's column pictures), and count pixels of given colours inside them.
// A blank or frame-only image must fail every check built on these.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gp::test::png {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes per pixel
  bool empty() const { return width <= 0 || height <= 0; }
  Rgb at(int x, int y) const {
    const std::uint8_t* p = rgb.data() + (std::size_t(y) * width + x) * 3;
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Rgb c) {
    std::uint8_t* p = rgb.data() + (std::size_t(y) * width + x) * 3;
    p[0] = std::uint8_t(c.r), p[1] = std::uint8_t(c.g), p[2] = std::uint8_t(c.b);
  }
};

// Decodes a PNG to RGB (alpha dropped); empty image (and `error` set) on failure.
Image load(const std::filesystem::path& path, std::string* error = nullptr);
// An image of the same size filled with one colour (the "blank figure" for the checkers' own test).
Image filled(int width, int height, Rgb c);

// Pixel rectangle, inclusive: the frame lines themselves are at x0, x1, y0, y1.
struct Box {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
  bool contains(const Box& o) const { return o.x0 >= x0 && o.x1 <= x1 && o.y0 >= y0 && o.y1 <= y1; }
  bool inside(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

using PixelTest = std::function<bool(Rgb)>;

// Axis-aligned rectangles whose four sides are drawn with pixels passing `line`
// (≥ 95 % of each side), sides at least min_side pixels long.
std::vector<Box> rectangles(const Image& im, const PixelTest& line, int min_side);
// The outermost of those (not inside another): the plot boxes of a PLplot figure.
std::vector<Box> outer(const std::vector<Box>& boxes);

// Pixels within `tol` (per channel) of the colour c.
PixelTest near(Rgb c, int tol = 24);

// Pixels passing `test` strictly inside `box` (its frame lines and `margin` more
// pixels excluded), minus those inside any of `exclude` (legend boxes) widened by `margin`.
struct Census {
  long count = 0;
  int x_min = 0, x_max = -1;       // horizontal extent of the matching pixels
  double span = 0;                 // fraction of the box's interior columns holding at least one
  double mean_y_left = 0, mean_y_right = 0;  // mean row of matches in the left / right third (image rows grow downwards)
  long count_left = 0, count_right = 0;
};
Census census(const Image& im, const Box& box, const PixelTest& test, const std::vector<Box>& exclude = {}, int margin = 2);

// The Okabe–Ito palette of src/figures/plot.cpp (PLplot colour map 0), by name.
namespace colours {
inline constexpr Rgb Black{0, 0, 0}, Orange{230, 159, 0}, SkyBlue{86, 180, 233}, Green{0, 158, 115}, Yellow{240, 228, 66},
    Blue{0, 114, 178}, Vermilion{213, 94, 0}, Purple{204, 121, 167}, Grey{140, 140, 140}, White{255, 255, 255};
}

}  // namespace gp::test::png
