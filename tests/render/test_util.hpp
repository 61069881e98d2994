// Helpers shared by the renderer tests.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "draw_list.hpp"
#include "image.hpp"

namespace gp::render::test {

// A fresh, empty folder under the system temp dir for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("gp_render_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Options that show only the main view (no overview, colour bar, text or close-up).
inline ViewOptions bare_view(int w, int h) {
  ViewOptions v;
  v.width = w;
  v.height = h;
  v.show_overview = false;
  v.show_colour_bar = false;
  v.show_text = false;
  v.detail_rows = -1;
  return v;
}

inline int channel_diff(const RgbaImage& a, int x, int y, const Rgba& c) {
  const std::uint8_t* p = a.at(x, y);
  int d = std::abs(p[0] - c.r);
  d = std::max(d, std::abs(p[1] - c.g));
  return std::max(d, std::abs(p[2] - c.b));
}

// Image comparison with an anti-aliasing allowance: pixels whose largest
// channel difference exceeds `pixel_tol` are "bad"; the images match when
// bad pixels are at most `bad_fraction` of all and the mean absolute channel
// difference is at most `mean_tol`.
struct ImageDiff {
  bool same_size = false;
  long bad_pixels = 0;
  double bad_fraction = 1, mean_abs = 255;
};
inline ImageDiff compare(const RgbaImage& a, const RgbaImage& b, int pixel_tol) {
  ImageDiff d;
  if (a.width != b.width || a.height != b.height) return d;
  d.same_size = true;
  double sum = 0;
  const long n = static_cast<long>(a.width) * a.height;
  for (long i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(a.pixels[4 * i + c] - b.pixels[4 * i + c]);
      worst = std::max(worst, diff);
      sum += diff;
    }
    if (worst > pixel_tol) ++d.bad_pixels;
  }
  d.bad_fraction = static_cast<double>(d.bad_pixels) / n;
  d.mean_abs = sum / (3.0 * n);
  return d;
}

}  // namespace gp::render::test
