#include "cli/figure_pictures.hpp"

#ifdef GRAINPULSE_HAVE_RENDER
#include <algorithm>
#include <cstring>

#include "frame_renderer.hpp"
#include "png_writer.hpp"
#endif

namespace gp {

#ifdef GRAINPULSE_HAVE_RENDER
namespace {

// One still per column (total contact force colouring: at rest that is the
// static load, so the force chains show how voids and heavy grains reroute
// it), all on one force scale, placed side by side.
void draw_columns(const std::vector<figures::ColumnPicture>& cols, const int rows, const std::filesystem::path& path) {
  if (cols.empty()) return;
  render::ViewOptions v;
  v.width = 460, v.height = 1000;
  v.colouring = Colouring::ForceTotal;
  v.window_rows = rows;
  v.detail_rows = -1;        // no close-up: there is no pulse
  v.show_overview = false;   // the kinetic-energy profile of a column at rest is empty
  v.camera_depth = 0.5 * (rows - 1);
  double fmax = 0;
  for (const auto& c : cols) fmax = std::max(fmax, render::measure_scales(c.snapshot, v).force_max);
  v.force_max = fmax;
  std::vector<render::RgbaImage> imgs;
  for (const auto& c : cols) {
    v.title = c.title;
    imgs.push_back(render::render_image(c.snapshot, v));
  }
  render::RgbaImage all;
  all.height = imgs.front().height;
  for (const auto& im : imgs) all.width += im.width;
  all.pixels.assign(std::size_t(all.width) * all.height * 4, 0);
  int x0 = 0;
  for (const auto& im : imgs) {
    for (int y = 0; y < im.height && y < all.height; ++y)
      std::memcpy(all.pixels.data() + (std::size_t(y) * all.width + x0) * 4, im.at(0, y), std::size_t(im.width) * 4);
    x0 += im.width;
  }
  render::write_png(path, all);
}

}  // namespace

figures::ColumnRenderer figure_column_renderer() { return draw_columns; }
#else
figures::ColumnRenderer figure_column_renderer() { return {}; }
#endif

}  // namespace gp
