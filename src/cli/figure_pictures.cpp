#include "cli/figure_pictures.hpp"

#ifdef GRAINPULSE_HAVE_RENDER
#include <algorithm>
#include <cmath>
#include <cstring>

#include "draw_list.hpp"
#include "gl_backend.hpp"
#include "gl_context.hpp"
#include "png_writer.hpp"
#endif

namespace gp {

#ifdef GRAINPULSE_HAVE_RENDER
namespace {

// A column at rest has no time, front or speed to report: keep only the
// title line of the renderer's header (and the colour bar, depth ticks).
void drop_run_status(render::DrawList& list) {
  auto& t = list.overlay.texts;
  std::erase_if(t, [](const render::TextItem& x) {
    return x.text.rfind("t = ", 0) == 0 || x.text.rfind("t=", 0) == 0 || x.text == "window" || x.text.rfind("colour: ", 0) == 0;
  });
}

// The renderer lays a frame out for a movie: a narrow column centred in the
// frame, the colour bar at its right edge. For a still of a few columns side
// by side, move the colour bar (and its ticks, labels, title) next to the
// column and the title above it, so cropping leaves no empty band.
void pull_in_colour_bar_and_title(render::DrawList& list) {
  const render::Rect col = list.column.clip;
  if (col.empty()) return;
  const float gap = 40;
  if (list.has_colour_bar) {
    const float x0 = list.colour_bar.rect.x0 - 1, dx = col.x1 + gap - list.colour_bar.rect.x0;
    if (dx < 0) {
      list.colour_bar.rect.x0 += dx, list.colour_bar.rect.x1 += dx;
      for (auto& r : list.overlay.rects)
        if (r.rect.x0 >= x0) r.rect.x0 += dx, r.rect.x1 += dx;
      for (auto& g : list.overlay.segments)
        if (std::min(g.a.x, g.b.x) >= x0) g.a.x += dx, g.b.x += dx;
      for (auto& t : list.overlay.texts)
        if (t.pos.x >= x0) t.pos.x += dx;
    }
  }
  render::TextItem axis;  // the depth ticks carry no unit: name the axis, in the ticks' style
  const float axis_scale_guess = list.overlay.texts.empty() ? 1.0f : list.overlay.texts.front().scale;
  for (auto& t : list.overlay.texts) {
    if (t.pos.y < col.y0 - 1 && t.pos.x < col.x0) t.pos.x = col.x0 - 35 * axis_scale_guess;  // the title: the one text left in the header band
    else if (t.pos.x < col.x0) axis.colour = t.colour, axis.scale = t.scale;
  }
  axis.text = "depth (rows below the surface)";
  axis.pos = {col.x0 - 30 * axis.scale, 0.5f * (col.y0 + col.y1)};
  axis.align = render::Align::Centre;
  axis.vertical = true;
  list.overlay.texts.push_back(axis);
}

// Mass defects by fill, not by ring. The renderer marks a heavy grain with a thick dark ring drawn
// inside its radius, which in a still reads as a smaller grain (Fig. 10's grains all have the same
// size): here every grain keeps the pristine grain's thin rim, and the mass shows in the fill —
// pale sand for heavier grains, mid-grey for lighter ones, the pristine dark grey otherwise.
// (The sand is warm so that its antialiased edge against the dark rim never passes through the
// cool grey of the void rings, (150, 152, 168).) Periodic images keep their halved alpha.
constexpr render::Rgba kHeavyFill{214, 204, 170, 255}, kLightFill{112, 116, 132, 255};
void mark_masses_by_fill(const ColumnSnapshot& s, render::DrawList& list) {
  if (s.mass.empty()) return;
  const render::Rgba rim{30, 32, 40, 255};
  for (auto& d : list.column.disks) {
    if (d.grain < 0 || (!s.present.empty() && !s.present[d.grain])) continue;
    const double rel = s.mass[d.grain] / s.pristine_mass;
    if (std::fabs(rel - 1) < 1e-9) continue;
    const std::uint8_t alpha = d.fill.a;
    d.fill = rel > 1 ? kHeavyFill : kLightFill;
    d.fill.a = alpha;
    d.outline = rim;
    d.outline.a = alpha;
    d.outline_width = std::max(0.6f, 0.08f * d.radius);  // the pristine grain's rim (render/column_view.cpp)
  }
}

// Columns of pixels that differ from the background, plus a margin: the
// renderer centres a narrow column in a wide frame.
void crop_to_content(render::RgbaImage& im, int margin) {
  const std::uint8_t* bg = im.at(0, 0);
  int lo = im.width, hi = -1;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (std::memcmp(im.at(x, y), bg, 3) != 0) lo = std::min(lo, x), hi = std::max(hi, x);
  if (hi < lo) return;
  lo = std::max(0, lo - margin), hi = std::min(im.width - 1, hi + margin);
  render::RgbaImage out;
  out.width = hi - lo + 1, out.height = im.height;
  out.pixels.resize(std::size_t(out.width) * out.height * 4);
  for (int y = 0; y < im.height; ++y)
    std::memcpy(out.pixels.data() + std::size_t(y) * out.width * 4, im.at(lo, y), std::size_t(out.width) * 4);
  im = std::move(out);
}

// One still per column (total contact force colouring: at rest that is the
// static load, so the force chains show how voids and heavy grains reroute
// it), all on one force scale, placed side by side.
void draw_columns(const std::vector<figures::ColumnPicture>& cols, const int rows, const std::filesystem::path& path) {
  if (cols.empty()) return;
  render::ViewOptions v;
  v.width = 900, v.height = 1000;  // ≥ 840 px wide: the renderer's text at 2 px per font unit
  v.colouring = Colouring::ForceTotal;
  v.window_rows = rows;
  v.detail_rows = -1;        // no close-up: there is no pulse
  v.show_overview = false;   // the kinetic-energy profile of a column at rest is empty
  v.camera_depth = 0.5 * (rows - 1);
  double fmax = 0;
  for (const auto& c : cols) fmax = std::max(fmax, render::measure_scales(c.snapshot, v).force_max);
  v.force_max = fmax;
  auto ctx = render::make_offscreen_context(v.width, v.height);
  render::GlRasteriser raster(*ctx);
  std::vector<render::RgbaImage> imgs;
  for (const auto& c : cols) {
    v.title = c.title;
    render::DrawList list = render::build_draw_list(c.snapshot, v);
    drop_run_status(list);
    mark_masses_by_fill(c.snapshot, list);
    pull_in_colour_bar_and_title(list);
    render::RgbaImage im;
    im.width = v.width, im.height = v.height;
    raster.render(list, im.pixels);
    crop_to_content(im, 12);
    imgs.push_back(std::move(im));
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
