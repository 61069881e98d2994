#include "png_content.hpp"

#include <algorithm>
#include <cstdlib>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO_WARNINGS
#include <stb/stb_image.h>

namespace gp::test::png {

Image load(const std::filesystem::path& path, std::string* error) {
  Image im;
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
  if (!data) {
    if (error) *error = std::string("cannot decode ") + path.string() + ": " + stbi_failure_reason();
    return im;
  }
  im.width = w, im.height = h;
  im.rgb.assign(data, data + std::size_t(w) * h * 3);
  stbi_image_free(data);
  return im;
}

Image filled(int width, int height, Rgb c) {
  Image im;
  im.width = width, im.height = height;
  im.rgb.resize(std::size_t(width) * height * 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) im.set(x, y, c);
  return im;
}

namespace {

constexpr int kGap = 8, kEnd = 12;
constexpr std::size_t kMaxBoxes = 64;

struct Run {
  int y, x0, x1;
};

double column_fraction(const Image& im, int x, int y0, int y1, const PixelTest& line) {
  if (x < 0 || x >= im.width) return 0;
  int hit = 0;
  for (int y = y0; y <= y1; ++y) hit += line(im.at(x, y));
  return double(hit) / (y1 - y0 + 1);
}

// Best of x and its neighbour (antialiased 1 px lines land on two columns).
double side_fraction(const Image& im, int x, int y0, int y1, const PixelTest& line) {
  return std::max({column_fraction(im, x, y0, y1, line), column_fraction(im, x - 1, y0, y1, line),
                   column_fraction(im, x + 1, y0, y1, line)});
}

}  // namespace

std::vector<Box> rectangles(const Image& im, const PixelTest& line, int min_side) {
  std::vector<Run> runs;
  for (int y = 0; y < im.height; ++y) {
    int x = 0;
    while (x < im.width) {
      if (!line(im.at(x, y))) {
        ++x;
        continue;
      }
      // A run of line pixels, bridging gaps of up to kGap pixels (where a curve
      // crosses the frame, the antialiased frame pixel takes the curve's tint).
      const int a = x;
      int last = x;
      while (x < im.width && x - last <= kGap) {
        if (line(im.at(x, y))) last = x;
        ++x;
      }
      x = last + 1;
      // Trim solid stretches shorter than kEnd at either end: a legend's edge a few pixels inside a
      // frame would otherwise join the frame's vertical sides across the gap.
      int lo = a, hi = last;
      auto solid_from = [&](int from, int step) {
        int n = 0;
        for (int i = from; i >= lo && i <= hi && line(im.at(i, y)); i += step) ++n;
        return n;
      };
      while (lo <= hi && solid_from(lo, +1) < kEnd) {
        while (lo <= hi && line(im.at(lo, y))) ++lo;
        while (lo <= hi && !line(im.at(lo, y))) ++lo;
      }
      while (hi >= lo && solid_from(hi, -1) < kEnd) {
        while (hi >= lo && line(im.at(hi, y))) --hi;
        while (hi >= lo && !line(im.at(hi, y))) --hi;
      }
      // A line is thin: 3 rows above or below it, most of its extent is not line (a filled
      // area or a blank page of the line's colour gives no runs).
      auto fraction_at = [&](int yy) {
        if (yy < 0 || yy >= im.height) return 0.0;
        int n = 0;
        for (int i = lo; i <= hi; ++i) n += line(im.at(i, yy));
        return double(n) / (hi - lo + 1);
      };
      if (hi - lo + 1 >= min_side && (fraction_at(y - 3) < 0.5 || fraction_at(y + 3) < 0.5)) runs.push_back({y, lo, hi});
    }
  }
  std::vector<Box> found;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = i + 1; j < runs.size(); ++j) {
      const Run &t = runs[i], &b = runs[j];
      if (b.y - t.y < min_side || std::abs(t.x0 - b.x0) > 2 || std::abs(t.x1 - b.x1) > 2) continue;
      if (side_fraction(im, t.x0, t.y, b.y, line) < 0.95 || side_fraction(im, t.x1, t.y, b.y, line) < 0.95) continue;
      const Box box{t.x0, t.y, t.x1, b.y};
      // A 2 px line gives the same box twice, one pixel apart: keep the first.
      const bool dup = std::any_of(found.begin(), found.end(), [&](const Box& o) {
        return std::abs(o.x0 - box.x0) <= 3 && std::abs(o.x1 - box.x1) <= 3 && std::abs(o.y0 - box.y0) <= 3 &&
               std::abs(o.y1 - box.y1) <= 3;
      });
      if (!dup) found.push_back(box);
      if (found.size() >= kMaxBoxes) return found;  // no figure has this many: the caller reports the count
    }
  return found;
}

std::vector<Box> outer(const std::vector<Box>& boxes) {
  std::vector<Box> out;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    bool inner = false;
    for (std::size_t j = 0; j < boxes.size(); ++j)
      if (i != j && boxes[j].contains(boxes[i]) && (boxes[j].width() > boxes[i].width() + 6 || boxes[j].height() > boxes[i].height() + 6))
        inner = true;
    if (!inner) out.push_back(boxes[i]);
  }
  std::sort(out.begin(), out.end(), [](const Box& a, const Box& b) { return a.x0 != b.x0 ? a.x0 < b.x0 : a.y0 < b.y0; });
  return out;
}

PixelTest near(Rgb c, int tol) {
  return [c, tol](Rgb p) { return std::abs(p.r - c.r) <= tol && std::abs(p.g - c.g) <= tol && std::abs(p.b - c.b) <= tol; };
}

Census census(const Image& im, const Box& box, const PixelTest& test, const std::vector<Box>& exclude, int margin) {
  Census c;
  const int x0 = box.x0 + 1 + margin, x1 = box.x1 - 1 - margin, y0 = box.y0 + 1 + margin, y1 = box.y1 - 1 - margin;
  if (x1 < x0 || y1 < y0) return c;
  const int third = (x1 - x0 + 1) / 3;
  std::vector<bool> column(std::size_t(x1 - x0 + 1), false);
  double sum_left = 0, sum_right = 0;
  c.x_min = x1 + 1, c.x_max = x0 - 1;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      bool skip = false;
      for (const Box& e : exclude)
        if (x >= e.x0 - margin && x <= e.x1 + margin && y >= e.y0 - margin && y <= e.y1 + margin) skip = true;
      if (skip || !test(im.at(x, y))) continue;
      ++c.count;
      column[std::size_t(x - x0)] = true;
      c.x_min = std::min(c.x_min, x), c.x_max = std::max(c.x_max, x);
      if (x < x0 + third) sum_left += y, ++c.count_left;
      if (x > x1 - third) sum_right += y, ++c.count_right;
    }
  c.span = double(std::count(column.begin(), column.end(), true)) / double(column.size());
  c.mean_y_left = c.count_left ? sum_left / c.count_left : 0;
  c.mean_y_right = c.count_right ? sum_right / c.count_right : 0;
  return c;
}

}  // namespace gp::test::png
