// build_draw_list: window + layout + scales, then each part draws itself.
#include "draw_list.hpp"

#include <algorithm>
#include <cmath>

#include "camera.hpp"
#include "frame_geometry.hpp"

namespace gp::render {

void DrawLayer::clear() {
  clip = {};
  rects.clear();
  disks.clear();
  segments.clear();
  texts.clear();
}

void DrawList::clear() {
  column.clear();
  detail.clear();
  overview.clear();
  profiles.clear();
  profile_plots.clear();
  overlay.clear();
  has_colour_bar = false;
  colour_bar.stops.clear();
  colour_bar.ticks.clear();
  colour_bar.title.clear();
}

namespace detail {

WindowRows window_rows(const ColumnSnapshot& s, double depth, int wanted) {
  WindowRows w;
  if (s.rows <= 0) return w;
  w.shown = std::clamp(wanted, 1, s.rows);
  if (std::isnan(depth)) depth = std::isfinite(s.front_depth) ? s.front_depth : 0.0;
  w.centre_depth = clamp_camera_depth(depth, w.shown, s.rows);
  const double rc = (s.rows - 1) - w.centre_depth;  // centre row index
  w.row_lo = std::max(0, static_cast<int>(std::floor(rc - 0.5 * w.shown)) - 1);
  w.row_hi = std::min(s.rows - 1, static_cast<int>(std::ceil(rc + 0.5 * w.shown)) + 1);
  return w;
}

WindowRows main_window(const ColumnSnapshot& s, const ViewOptions& opt) {
  return window_rows(s, opt.camera_depth, opt.window_rows);
}

int detail_row_count(const ViewOptions& opt, const WindowRows& main) {
  if (opt.detail_rows < 0) return 0;
  const int n = opt.detail_rows > 0 ? opt.detail_rows
                : opt.zoom > 0    ? std::max(2, static_cast<int>(std::lround(main.shown / opt.zoom)))
                                  : std::clamp(opt.window_rows / 5, 8, 40);
  return n * 3 / 2 <= main.shown ? n : 0;  // a close-up must actually be closer
}

WindowRows detail_window(const ColumnSnapshot& s, const WindowRows& main, int rows) {
  // Centred on the front, but inside the main window so its band stays visible there.
  const double slack = 0.5 * (main.shown - rows);
  double d = std::isfinite(s.front_depth) ? s.front_depth : main.centre_depth;
  d = std::clamp(d, main.centre_depth - slack, main.centre_depth + slack);
  return window_rows(s, d, rows);
}

namespace {
double row_mean_z(const ColumnSnapshot& s, int r) {
  const int per = layer_size(s);
  double sum = 0;
  for (int c = 0; c < per; ++c) sum += s.z[static_cast<std::size_t>(r) * per + c];
  return sum / per;
}
}  // namespace

ColumnFrame column_frame(const ColumnSnapshot& s, const WindowRows& rows) {
  ColumnFrame f;
  f.rows = rows;
  const bool two_d = s.width > 1;
  f.periodic = two_d && s.box_width > 0;
  f.row_spacing = two_d ? s.r_c * std::sqrt(3.0) / 2 : s.r_c;
  if (f.rows.row_hi < f.rows.row_lo) return f;

  // Local spacing from the rows actually in the window (gravity compresses the column).
  const int lo = f.rows.row_lo, hi = f.rows.row_hi;
  if (hi > lo) {
    const double dz = (row_mean_z(s, hi) - row_mean_z(s, lo)) / (hi - lo);
    if (dz > 0) f.row_spacing = dz;
  }
  const double rc = (s.rows - 1) - f.rows.centre_depth;
  const int r0 = std::clamp(static_cast<int>(std::floor(rc)), 0, s.rows - 1);
  const int r1 = std::min(r0 + 1, s.rows - 1);
  const double z0 = row_mean_z(s, r0), z1 = row_mean_z(s, r1);
  f.z_centre = z0 + (rc - r0) * (r1 > r0 ? z1 - z0 : f.row_spacing);

  double xsum = 0;
  const std::size_t first = static_cast<std::size_t>(lo) * layer_size(s);
  const std::size_t last = static_cast<std::size_t>(hi + 1) * layer_size(s);
  for (std::size_t i = first; i < last; ++i) xsum += s.x[i];
  f.x_centre = xsum / static_cast<double>(last - first);
  // 2D and 3D: one periodic cell plus half a grain each side; 1D: the grain and a margin.
  f.half_width = two_d ? 0.5 * s.box_width + 0.5 * s.r_c : 0.75 * s.r_c;
  return f;
}

void set_panel(ColumnFrame& f, const Rect& panel) {
  f.panel = panel;
  f.scale = panel.height() / (f.rows.shown * f.row_spacing);
}

FrameScales resolve_scales(const ColumnSnapshot& s, const ViewOptions& opt) {
  const bool need = opt.ke_log10.automatic() || opt.profile_log10.automatic() ||
                    std::isnan(opt.force_max) || std::isnan(opt.dynamic_max);
  const SceneScales m = need ? measure_scales(s, opt) : SceneScales{};
  FrameScales sc;
  auto log_range = [](Range r, double max, double decades) {
    if (!r.automatic()) return ColourScale{ScaleKind::Log10, r.lo, r.hi};
    // Nothing moving yet: any range draws every grain at the map's low end.
    const double hi = max > 0 ? std::log10(max) : -6.0;
    return ColourScale{ScaleKind::Log10, hi - decades, hi};
  };
  sc.ke = log_range(opt.ke_log10, m.ke_max, opt.ke_decades);
  sc.profile = log_range(opt.profile_log10, m.row_ke_max, opt.profile_decades);
  const double fmax = std::isnan(opt.force_max) ? m.force_max : opt.force_max;
  sc.force = {ScaleKind::Linear, 0.0, fmax > 0 ? fmax : 1.0};
  const double dmax = std::isnan(opt.dynamic_max) ? m.dynamic_max : opt.dynamic_max;
  sc.dynamic = {ScaleKind::Symmetric, 0.0, dmax > 0 ? dmax : 1.0};
  return sc;
}

}  // namespace detail

SceneScales measure_scales(const ColumnSnapshot& s, const ViewOptions& opt) {
  SceneScales m;
  const int per = detail::layer_size(s);
  const std::size_t n = static_cast<std::size_t>(s.rows) * per;
  if (s.rows <= 0 || s.vz.size() < n) return m;
  for (int r = 0; r < s.rows; ++r) {
    double row = 0;
    for (int c = 0; c < per; ++c) {
      const int i = r * per + c;
      if (!s.present.empty() && !s.present[i]) continue;
      const double ke = kinetic_energy(s, i);
      m.ke_max = std::max(m.ke_max, ke);
      row += ke;
    }
    m.row_ke_max = std::max(m.row_ke_max, row);
  }
  const detail::WindowRows w = detail::main_window(s, opt);
  const std::int32_t first = w.row_lo * per, last = (w.row_hi + 1) * per;
  const bool cut = detail::cut_open(s);
  for (std::size_t k = 0; k < s.ca.size(); ++k) {
    const std::int32_t a = s.ca[k];
    if (a < first || a >= last) continue;
    if (cut && !(detail::in_cut(s, a) && detail::in_cut(s, s.cb[k]))) continue;  // only drawn contacts set the scale
    if (k < s.force_total.size()) m.force_max = std::max(m.force_max, s.force_total[k]);
    if (k < s.force_dynamic.size()) m.dynamic_max = std::max(m.dynamic_max, std::fabs(s.force_dynamic[k]));
  }
  return m;
}

void build_draw_list(const ColumnSnapshot& s, const ViewOptions& opt, DrawList& out) {
  out.clear();
  out.width = opt.width;
  out.height = opt.height;
  out.background = detail::kBackground;

  using namespace detail;
  ColumnFrame main = column_frame(s, main_window(s, opt));
  const int close_rows = detail_row_count(opt, main.rows);
  ColumnFrame close = close_rows > 0 ? column_frame(s, detail_window(s, main.rows, close_rows)) : ColumnFrame{};
  const bool have_rows = s.rows > 0;
  const Layout L = compute_layout(opt, have_rows ? main.world_aspect() : 1.0,
                                  have_rows && close_rows > 0 ? close.world_aspect() : 0.0);
  set_panel(main, L.column);
  const FrameScales scales = resolve_scales(s, opt);

  if (have_rows) {
    draw_column(s, opt, main, scales, L, {"window", "window"}, out.column, out);
    if (close_rows > 0) {
      set_panel(close, L.detail);
      draw_column(s, opt, close, scales, L, {"front close-up", "front"}, out.detail, out);
      const double half = 0.5 * close.rows.shown;
      const Rect band{main.panel.x0, main.depth_to_y(close.rows.centre_depth - half), main.panel.x1,
                      main.depth_to_y(close.rows.centre_depth + half)};
      draw_zoom_band(band, close.panel, L, out);
    }
    if (opt.show_overview) draw_overview(s, opt, main, scales, L, out);
    if (opt.show_profiles) draw_profiles(s, opt, main, L, out);
  }
  if (opt.show_colour_bar) draw_colour_bar(opt, scales, L, out);
  if (opt.show_text) draw_header(s, opt, L, out);
}

DrawList build_draw_list(const ColumnSnapshot& s, const ViewOptions& opt) {
  DrawList out;
  build_draw_list(s, opt, out);
  return out;
}

}  // namespace gp::render
